// The cut graph of an integer-grid map (issue 28; Documentation/plans/issue-28-integer-grid.md
// §2): the edges along which a surface is cut open into discs, so that each disc can be mapped
// to the plane, the frame field combed on it without a jump, and the map's seams joined across
// the cut by a rotation of a quarter turn and an integer translation (Bommes et al. 2009,
// "Mixed-integer quadrangulation").
//
// It starts from the edges the combing tree (FrameFieldTopology.h) does not cross: with the
// boundary they cut each component into a disc. Then it retracts: an interior cut edge at a
// vertex of cut degree 1 (boundary edges counted) that is not a cone is dropped, until none is
// left. What remains is
//   - a branch from every cone to the boundary, or to the other cones on a closed surface;
//   - paths joining the boundary loops (an annulus, a disc with holes);
//   - the 2g loops of the handles (a torus: two).
// At a cut vertex of degree 2 that is not a cone the combed matchings on both sides agree, so an
// arc, a chain of seam edges between nodes (cones, vertices of cut degree other than 2, and one
// vertex of each closed loop), has one rotation and one translation (Kälberer et al. 2007).
//
// Each mesh vertex becomes as many cut vertices as the cut separates its corners into: its fan
// is walked counter-clockwise and a new cut vertex starts at every cut edge. The cut mesh (the
// faces on the cut vertices) is checked to be a disc per component.
#pragma once

#include "Fields/FrameFieldTopology.h"
#include "Mesh/TriangleMesh.h"

#include <memory>
#include <vector>

namespace pqmesh
{

/// A maximal chain of seam edges between two nodes (or a closed loop through one node).
struct CutArc
{
  /// The mesh vertices along the arc, from node to node (the first repeated at the end of a
  /// closed loop).
  std::vector<Index> Vertices;
  /// The arc's edges, in order (Vertices[i] to Vertices[i + 1]).
  std::vector<Index> Edges;
  /// The matching (0 to 3) from the face on the arc's left (the face in which Vertices[i] →
  /// Vertices[i + 1] runs counter-clockwise) to the face on its right: the same for every edge
  /// of the arc.
  int Matching = 0;
};

struct CutGraph
{
  /// Per edge: 1 where the surface is cut (seams and boundary edges), else 0.
  std::vector<char> Cut;
  /// Per face, the cut vertex of each corner (3 per face, in the face's corner order).
  std::vector<Index> CornerVertices;
  /// Per cut vertex, the mesh vertex it is a copy of.
  std::vector<Index> Sources;
  /// The seams: interior cut edges, grouped into arcs.
  std::vector<CutArc> Arcs;
  /// Per edge, the arc it belongs to (kInvalidIndex for edges that are not seams).
  std::vector<Index> EdgeArcs;
  /// Per edge, the face on its arc's left (kInvalidIndex for edges that are not seams): across
  /// the seam, coordinates on the right are Rot^r x + t of those on the left (r the arc's
  /// Matching, t its translation).
  std::vector<Index> SeamLeftFaces;
  /// Mesh vertices where arcs end: cones, vertices of cut degree other than 2, and one vertex
  /// of each closed loop.
  std::vector<Index> Nodes;
  Index NumSeamEdges = 0;
  /// The mesh cut open along the seams (points: the sources'; faces: CornerVertices), a disc per
  /// component.
  std::unique_ptr<TriangleMesh> CutMesh;

  Index NumCutVertices() const { return static_cast<Index>(Sources.size()); }
};

/// The cut graph of `mesh` for the combed field `topology` (ComputeFrameFieldTopology on the
/// same mesh). Throws InputError when the topology does not match the mesh, NumericalError when
/// a component does not become a disc (a closed component with fewer than two cones has none)
/// or an arc's matchings disagree.
CutGraph ComputeCutGraph(const TriangleMesh& mesh, const FrameFieldTopology& topology);

} // namespace pqmesh
