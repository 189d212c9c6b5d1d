// Planarization: PQ perturbation (stage 6, thesis 4.3). Moves the vertices of a polygon mesh
// as little as possible so that its faces become planar, keeping it close to a reference
// surface and fair.
//
// Energy (4.25, 4.26), in units of the mesh's mean edge length L so that the weights do not
// depend on the model's size:
//   closeness  Σ_v ⟨v − p_v, n_v⟩² / L², with p_v the point of the reference nearest to v and
//              n_v the reference's (interpolated vertex) normal there: the tangent-plane
//              linearisation of ‖v − p_v‖², with p_v and n_v recomputed every iteration;
//   fairness   Σ ‖v⁺ − 2v + v⁻‖² / L² over the vertices with two neighbours along a polyline:
//              the two lines through the vertex (stage 5's LineIds: the neighbours on the same
//              line), or for a mesh without them its rows and columns (at an interior vertex
//              with four edges, the edges that share no face), and along the boundary where it
//              turns by less than CornerAngle.
// Constraints, one per quad and one per consecutive 4-tuple of an n-gon (triangles are planar):
//   DiagonalDistance  the signed distance between the diagonal lines over the mean diagonal,
//                     i.e. the signed Planarity: a triple product over frozen lengths, smooth,
//                     with a gradient that does not vanish at planarity;
//   AngleSum          Σ α_i − 2π (4.27, 4.28), zero exactly for planar convex quads. It is
//                     quadratic in the distance from planarity, so its gradient vanishes where
//                     it is satisfied: convergence slows down near the end (measured in
//                     planarization.md) and SQP uses no second derivatives of it.
// Solvers:
//   Penalty  minimises wclose·fclose + wfair·ffair + ρ/2 Σ c_f² by Gauss–Newton steps with
//            Levenberg–Marquardt damping (4.34; squared constraints, since Gauss–Newton needs a
//            sum of squares), raising ρ tenfold whenever a step fails to halve max |c_f|;
//   SQP      Newton–KKT steps (4.29–4.33) on the Lagrangian with the constraints' exact second
//            derivatives (DiagonalDistance). The KKT matrix [H Jᵀ; J −δI] is reduced to the
//            positive definite (H + JᵀJ/δ) h = −∇f − Jᵀc/δ, λ⁺ = (Jh + c)/δ, solved by a sparse
//            Cholesky factorisation (it fails exactly when the KKT matrix has the wrong
//            inertia; H is then shifted until it does not), and a backtracking line search on
//            the ℓ1 merit function f + ν‖c‖₁ takes the step.
// Both stop when the largest Planarity is at most Tolerance and the largest |AngleDefect| at
// most ConstraintTolerance (over the faces with a free corner and no reflex corner in the
// input; for AngleSum also every |c_f|), or, unconverged, when three planar iterates take no
// tenth off that defect. Fixed vertices (remark 4.3) are left out of the unknowns.
//
// Cost per iteration: closest points O(V log V_ref) in parallel, a sparse Cholesky
// factorisation (CHOLMOD, supernodal) of a matrix with 3 rows per free vertex; the symbolic
// analysis is done once. Results do not depend on the number of threads (CHOLMOD runs on the
// serial OpenBLAS build.sh installs).
#pragma once

#include "Mesh/PolygonMesh.h"
#include "Mesh/PolygonQuality.h"
#include "Mesh/TriangleMesh.h"
#include "Planarization/PlanarizationOptions.h"
#include "Support/Progress.h"

#include <array>
#include <string>
#include <vector>

namespace pqmesh
{

/// Which vertices stay where they are.

/// One iteration's figures (iteration 0: the input). Planarity over the faces with a free
/// corner (a face whose corners are all fixed cannot change).
struct PlanarizationStep
{
  /// ½ wclose fclose / L² at the iterate (before its step).
  double Closeness = 0;
  /// The rest of the energy: ½ wfair ffair / L², the anchor, convexity and edge-length terms.
  double Fairness = 0;
  double MaxPlanarity = 0;
  double MeanPlanarity = 0;
  double MaxConstraint = 0; ///< max |c_f|
  /// max |AngleDefect| over the faces of four or more corners with a free corner and none
  /// reflex in the input.
  double MaxAngleDefect = 0;
  double StepLength = 0; ///< the line-search factor (SQP) or 1 (penalty) of the step taken
  double Weight = 0;     ///< ρ (penalty) or ν (SQP merit)
};

struct PlanarizationResult
{
  PolygonMesh Mesh;
  /// Per vertex: distance moved, and distance to the reference surface.
  std::vector<double> Displacement;
  std::vector<double> Closeness;
  PolygonMeshQuality Quality;
  std::vector<PlanarizationStep> History;
  int Iterations = 0;
  bool Converged = false;
  Index NumFixed = 0;
  /// Faces whose corners are all fixed and whose planarity exceeds Tolerance: nothing can
  /// make them planar, and Converged speaks of the other faces. When every vertex is fixed
  /// and such a face exists, Converged is false.
  Index NumFrozenFaces = 0;
  Index NumConstraints = 0;
  Index NumFairnessTriples = 0;
  /// The reference's bounding-box diagonal (closeness figures are reported against it).
  double ReferenceDiagonal = 0;
  double MeanCloseness() const;
  double MaxCloseness() const;
};

/// Planarizes `mesh` near `reference`. `lineIds` is empty or has one entry per vertex: the
/// polylines of family 1 and 2 through it (stage 5's LineIds, kInvalidIndex for none).
/// A mesh without faces is returned as it is (converged). Faces may be pinched (visit a vertex
/// twice); the 4-tuples through the pinch are planar by themselves, and a corner repeated next
/// to itself counts once. Throws InputError for corners out of range, faces with fewer than
/// three corners, non-finite coordinates, a lineIds or FixedMask of the wrong size, or bad
/// option values; NumericalError when a step cannot be computed; CancelledError
/// when `progress` asks to stop. Not converging within MaxIterations is not an error: see Converged
/// and History.
PlanarizationResult PlanarizeMesh(const PolygonMesh& mesh, const TriangleMesh& reference,
  const std::vector<std::array<Index, 2>>& lineIds = {}, const PlanarizationOptions& options = {},
  const ProgressCallback& progress = {});

} // namespace pqmesh
