// Per-face frame fields and their topology: the field an integer-grid map follows (issue 28,
// Documentation/plans/issue-28-integer-grid.md §1).
//
// A frame is a pair of unit directions (u, v) in the plane of a face, positively ordered
// (u × v along the face normal), not necessarily orthogonal: the relative principal directions
// are conjugate, not orthogonal. Its four directions w = (u, v, −u, −v) are the iso-parameter
// directions of a quad grid; relabelling them by a quarter shift, (u, v) → (v, −u), keeps the
// frame and its order.
//
// Across an interior edge from face f to face g a direction is carried by its angle to the
// shared edge (the discrete Levi-Civita connection of the hinge). The matching r ∈ Z4 pairs
// direction k of f with direction k + r of g; it is the principal matching (Diamanti et al.
// 2014), the shift with the least total rotation Σ_k δ_k², δ_k = the angle from carried w_k^f to
// w_{k+r}^g in (−π, π]. The edge's rotation is the mean effort δ = (Σ_k δ_k) / 4, which for
// orthogonal frames is the usual rotation of the cross.
//
// The index of an interior vertex v is I_v = (K_v + Σ δ) / 2π, the sum over the edges around v
// counter-clockwise and K_v its angle defect. Because the four directions are a cyclic set, the
// sum telescopes: I_v is a multiple of 1/4 whatever the frames' skew, and Σ I_v = χ on a closed
// mesh (Gauss–Bonnet; each edge's δ enters its two end vertices with opposite signs). The cones
// are the vertices with I_v ≠ 0: valence 4 − 4 I_v in the quad grid (3 at +1/4, 5 at −1/4).
//
// Combing relabels each face's frame so that the matching is 0 across the edges of a spanning
// tree of the dual graph (a breadth-first search from the lowest face of each component): the
// integer-grid map's cut graph (Grid/CutGraph.h) starts from the edges the tree does not cross.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Mesh/TriangleMesh.h"

#include <vector>

namespace pqmesh
{

/// One frame per face: U and V are 3 × F, unit, in the face's plane, (U × V)·n_f > 0.
struct FaceFrameField
{
  Points U;
  Points V;
};

/// The frames of a vertex line-field pair (a curvature field's Directions1 and Directions2, or
/// the conjugate pair of ConjugateLineField.h): per face the valid corners' directions, signs
/// aligned to the first valid corner's, summed and projected onto the face's plane; V is negated
/// where needed for the positive order. Faces with no valid corner, or whose sums vanish, take
/// a neighbour's frame carried across their shared edge (breadth first). Throws InputError when
/// the field's size does not match the mesh or no face has a valid corner.
FaceFrameField FaceFramesFromField(const TriangleMesh& mesh, const CurvatureField& field);

/// The orthogonal frames of a vertex cross field (`arms`: one arm per vertex, in the tangent
/// plane of `normals`, such as SmoothLineField's Directions with Symmetry 4): per face the
/// corners' arms turned by the quarter turn nearest the first corner's arm, summed and projected
/// onto the face's plane as U, and V = n_f × U. Throws InputError when the sizes do not match or
/// an arm or normal is not finite.
FaceFrameField FaceFramesFromCrossField(
  const TriangleMesh& mesh, const Points& normals, const Points& arms);

struct FrameFieldTopology
{
  /// The combed frames: the input's relabelled by quarter shifts, matching 0 across TreeEdges.
  FaceFrameField Frames;
  /// Per edge, the matching from its face Faces[0] to Faces[1] (0 to 3; 0 on boundary edges):
  /// direction k of Faces[0] corresponds to direction (k + r) mod 4 of Faces[1].
  std::vector<int> Matchings;
  /// Per edge, the rotation δ (radians) from Faces[0] to Faces[1] (0 on boundary edges).
  std::vector<double> Rotations;
  /// Per vertex, 4 I_v: the index in quarters (0 at boundary and unreferenced vertices).
  std::vector<int> QuarterIndices;
  /// The vertices with a nonzero index, increasing.
  std::vector<Index> Cones;
  /// Σ 4 I_v: 4χ on a closed mesh.
  int QuarterIndexSum = 0;
  /// Per face, the edge to its parent in the combing tree (kInvalidIndex at a component's root).
  std::vector<Index> TreeEdges;
  /// Per edge, whether the combing tree crosses it.
  std::vector<char> InTree;
};

/// The matchings, indices, cones and combing of `frames` on `mesh`. Throws InputError when the
/// frames' sizes do not match the mesh or a frame is not finite, NumericalError when a vertex's
/// index is not within 1e-6 of a quarter (frames parallel in a face).
FrameFieldTopology ComputeFrameFieldTopology(
  const TriangleMesh& mesh, const FaceFrameField& frames);

/// Direction k (0 to 3, taken mod 4) of face f's frame: U, V, −U, −V.
Eigen::Vector3d FrameDirection(const FaceFrameField& frames, Index f, int k);

} // namespace pqmesh
