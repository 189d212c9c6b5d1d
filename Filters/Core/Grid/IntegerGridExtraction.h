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
//   4. where an iso-line crosses a boundary edge, the crossing is a point of the two cells on
//      either side of it, at its position along their perimeters;
//   5. a cell's points in the order of their positions along its perimeter (counter-clockwise)
//      are its polygon: four grid points inside, a trimmed polygon at the boundary, where the
//      boundary's arc between two crossings becomes their chord (the "trimmed" boundary of the
//      plan; boundary corners inside a cell are not kept yet). A crossing near a corner on the
//      surface is snapped to it (BoundarySnap), which removes the slivers of crossings that fall
//      next to a grid point. Cells broken by flipped faces
//      are counted, not output.
// A cone of the map is a mesh vertex at integer coordinates: 4 − 4 I cells meet there (3 at a
// cone of +1/4), so the quad mesh's irregular vertices are the cones.
#pragma once

#include "Grid/CutGraph.h"
#include "Grid/SeamlessParameterization.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/TriangleMesh.h"

#include <array>
#include <vector>

namespace pqmesh
{

struct IntegerGridExtractionOptions
{
  /// Barycentric tolerance for a grid point on an edge or at a vertex of a face.
  double Tolerance = 1e-9;
  /// A boundary crossing within this distance (in cells) of a cell corner that lies on the
  /// surface is dropped from that cell: the cell's polygon runs through the corner instead; and
  /// consecutive crossings of a cell closer than this times the median edge become one point.
  /// So the boundary makes no edge much shorter than this share of the spacing (0: every
  /// crossing is kept as it is).
  double BoundarySnap = 0.25;
};

/// Where a grid point lies on the surface.
enum class GridPointLocation
{
  Vertex, ///< at a mesh vertex (every cone is one)
  Edge,   ///< inside a mesh edge
  Face,   ///< inside a mesh face
};

struct IntegerGridMesh
{
  /// The polygon mesh: grid points and boundary crossings, and the cells as counter-clockwise
  /// polygons (quads inside, trimmed cells at the boundary).
  PolygonMesh Mesh;
  /// Per point: where it lies, and the mesh vertex, edge or face it lies at or in.
  std::vector<GridPointLocation> Locations;
  std::vector<Index> Elements;
  /// Per point, whether it is where an iso-line crosses the surface's boundary (else a grid
  /// point, both coordinates integers).
  std::vector<char> OnBoundary;
  Index NumQuads = 0; ///< whole cells
  Index NumTrimmed =
    0; ///< cells the boundary trims, output as polygons of their inside corners and crossings
  /// Cells at the boundary left with fewer than three points (snapped away: slivers).
  Index NumDroppedCells = 0;
  /// Cells whose pieces do not fit together (around flipped faces): not output, a hole.
  Index NumIncompleteCells = 0;
  /// Links between pieces that disagree on the cell's rotation (0 for a valid map).
  Index NumInconsistentLinks = 0;
};

/// The quads of the integer-grid map `map` of `mesh` cut by `cut`. Throws InputError when the
/// inputs do not match the mesh.
IntegerGridMesh ExtractIntegerGrid(const TriangleMesh& mesh, const CutGraph& cut,
  const SeamlessParameterization& map, const IntegerGridExtractionOptions& options = {});

} // namespace pqmesh
