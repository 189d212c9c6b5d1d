// The quad mesh of an integer-grid map (issue 28; Documentation/plans/issue-28-integer-grid.md
// §4): its vertices are the points where both coordinates are integers, its faces the unit
// cells [i, i + 1] × [j, j + 1] of the map, glued across the mesh's faces and seams.
//
// The extraction works by cells rather than by tracing iso-lines (QEx, Ebke et al. 2013, traces;
// both give the same mesh for a map without fold-overs):
//   1. per face, the cells whose interior its (u, v) triangle overlaps with positive area: one
//      piece each (a triangle meets a square in a convex piece);
//   2. across each interior edge, the pieces on both sides of the cells the edge passes through
//      are one cell; across a seam the other side's cell is the transition's image, its corners
//      rotated by the arc's matching (a union-find with the rotation on its links);
//   3. per piece, the cell corners inside the face's closed triangle are grid points, identified
//      by where they lie: at a mesh vertex, on an edge (by its position along it) or inside a
//      face;
//   4. a cell whose four corners are four distinct grid points is a quad, its corners
//      counter-clockwise; the others (cells the boundary trims, cells broken by flipped faces)
//      are counted, not output.
// A cone of the map is a mesh vertex at integer coordinates: 4 − 4 I cells meet there (3 at a
// cone of +1/4), so the quad mesh's irregular vertices are the cones.
#pragma once

#include "Grid/CutGraph.h"
#include "Grid/SeamlessParameterization.h"
#include "Mesh/TriangleMesh.h"

#include <array>
#include <vector>

namespace pqmesh
{

struct IntegerGridExtractionOptions
{
  /// Barycentric tolerance for a grid point on an edge or at a vertex of a face.
  double Tolerance = 1e-9;
};

/// Where a grid point lies on the surface.
enum class GridPointLocation
{
  Vertex, ///< at a mesh vertex (every cone is one)
  Edge,   ///< inside a mesh edge
  Face,   ///< inside a mesh face
};

struct IntegerGridQuads
{
  /// The quad mesh: grid points (3 × N) and cells as counter-clockwise corner quadruples.
  Points Coordinates = Points(3, 0);
  std::vector<std::array<Index, 4>> Quads;
  /// Per grid point: where it lies, and the mesh vertex, edge or face it lies at or in.
  std::vector<GridPointLocation> Locations;
  std::vector<Index> Elements;
  /// Cells seen on the surface that are not quads: trimmed by the boundary, or whose pieces do
  /// not fit together (flipped faces).
  Index NumIncompleteCells = 0;
  /// Links between pieces that disagree on the cell's rotation (0 for a valid map).
  Index NumInconsistentLinks = 0;
};

/// The quads of the integer-grid map `map` of `mesh` cut by `cut`. Throws InputError when the
/// inputs do not match the mesh.
IntegerGridQuads ExtractIntegerGrid(const TriangleMesh& mesh, const CutGraph& cut,
  const SeamlessParameterization& map, const IntegerGridExtractionOptions& options = {});

} // namespace pqmesh
