// The seamless map of a combed frame field (issue 28; Documentation/plans/issue-28-integer-grid.md
// §3): per cut vertex coordinates (u, v) whose gradients follow the frames, continuous across the
// cut up to a quarter-turn rotation and a translation, and with integer cones and translations
// an integer-grid map (Bommes et al. 2009), whose integer iso-lines are the quad mesh.
//
// Energy, frame-relative: per face f with frame (U_f, V_f) and spacing h, the derivatives of the
// map along the frame directions should be the unit vectors of the grid,
//     E = Σ_f A_f ( s (h ∂_U u − 1)² + (h ∂_V u)² + (h ∂_U v)² + s (h ∂_V v − 1)² ),
// the scale terms weighted by s = ScaleWeight (≤ 1: the iso-lines keep to the frames and their
// spacing gives, as curvature lines' spacing does),
// an anisotropic Dirichlet energy (the affine map that sends a skew frame to the unit square,
// per face): its minimiser is exact where the frames are integrable (a constant frame on a flat
// disc gives the affine map). It is the Frobenius form of MIQ's ‖J − J*‖² in the frame's basis,
// so skew frames do not favour one family.
//
// Constraints, for each seam edge of arc a (CutGraph.h), at both its ends: the copy on the arc's
// right is x_R = Rot^r x_L + t_a, r the arc's matching and Rot the quarter turn; one cut vertex
// per component is fixed at 0 (a cone's when it has one). They are eliminated, x = P y, by
// substitution: each constraint expresses one unknown of coefficient ±1 (a right copy where it
// can) by the others, so the coefficients stay integers and integer free unknowns give integer
// eliminated ones. The integer unknowns are the free unknowns the cones' coordinates and the
// translations depend on; MixedIntegerRounding.h rounds them greedily.
#pragma once

#include "Fields/FrameFieldTopology.h"
#include "Grid/CutGraph.h"
#include "Mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace pqmesh
{

/// A face whose map's determinant (SeamlessParameterization::Determinants) is at most this is
/// flipped or collapsed.
constexpr double kCollapsedDeterminant = 1e-6;

struct SeamlessParameterizationOptions
{
  /// The grid's spacing in model units: the edge length of the quads (> 0).
  double Spacing = 0;
  /// Round the cones and translations to integers (false: the continuous seamless map).
  bool Integer = true;
  /// MixedIntegerOptions::BatchDistance.
  double BatchDistance = 0.05;
  /// The weight of the energy's scale terms (h ∂_U u − 1)² and (h ∂_V v − 1)² against its
  /// alignment terms (h ∂_V u)² and (h ∂_U v)² (weight 1): below 1 the spacing may vary where
  /// the frames ask for it (curvature lines spread and converge) so that the iso-lines follow
  /// the frames more closely. 1: the plain frame-relative Dirichlet energy. On the default
  /// surface 0.1 raised the corner angles' p1 from 53.5° to 73.9° and let stage 6 converge in
  /// 6–13 iterations (it did not in 100 at 1), for a panel-area spread of 7.6 against 4.4.
  double ScaleWeight = 0.1;
  /// Stiffening rounds while faces flip: the flipped faces and those within two rings of them
  /// weigh more, each by StiffeningFactor times its distortion |J − I|² (J the Jacobian in the
  /// frame's basis), at most 5 times its weight per round, and the map is solved again.
  int StiffeningIterations = 5;
  double StiffeningFactor = 1;
};

struct SeamlessParameterization
{
  /// Per cut vertex (CutGraph::Sources), the map's (u, v): 2 × NumCutVertices.
  Eigen::Matrix2Xd Coordinates;
  /// Per arc, its translation t_a (integers when rounded).
  std::vector<Eigen::Vector2d> Translations;
  /// Per face, det of the map's Jacobian in the frame's basis, h² det [∂_U ∂_V](u, v): 1 where
  /// the map follows the frame, ≤ 0 where the face is flipped.
  std::vector<double> Determinants;
  /// Faces whose determinant is at most kCollapsedDeterminant: flipped, or collapsed to (nearly)
  /// a point or a segment of the plane.
  Index NumFlippedFaces = 0;
  /// The largest |x_R − (Rot^r x_L + t)| over the seams' ends.
  double MaxSeamResidual = 0;
  /// The largest distance of a cone's coordinate or a translation from an integer (0 when
  /// rounded, up to rounding).
  double MaxIntegerResidual = 0;
  /// The energy E over the total area (unweighted; 0 for a map that follows the frames
  /// exactly) at the continuous and the returned map of the last solve.
  double ContinuousEnergy = 0;
  double Energy = 0;
  Index NumUnknowns = 0;        ///< after elimination
  Index NumIntegerUnknowns = 0; ///< of those
  int RoundingSteps = 0;        ///< of the last solve
  int StiffeningRounds = 0;     ///< solves after the first
};

/// The seamless map of `topology`'s combed frames on `mesh`, cut by `cut` (both computed on
/// `mesh`). Throws InputError for inputs that do not match or options out of range,
/// NumericalError when the system cannot be solved.
SeamlessParameterization ComputeSeamlessParameterization(const TriangleMesh& mesh,
  const FrameFieldTopology& topology, const CutGraph& cut,
  const SeamlessParameterizationOptions& options);

/// Rot^r (a quarter turn counter-clockwise, r taken mod 4) applied to x.
Eigen::Vector2d RotateQuarters(const Eigen::Vector2d& x, int r);

} // namespace pqmesh
