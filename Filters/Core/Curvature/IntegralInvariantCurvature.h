// Curvature from integral invariants (Pottmann, Wallner, Yang, Lai, Hu 2007, "Principal
// curvatures from the integral invariant viewpoint"; the thesis' choice, section 3.2): principal
// component analysis of the ball neighbourhood V = B_r(p) ∩ (the side of the surface opposite
// its normals).
//
// The moments of V (volume, first and second) are computed exactly for the piecewise-linear
// surface, with no sampling: by the divergence theorem they are integrals over the surface patch
// B_r(p) ∩ S (its triangles clipped exactly against the ball) and over the spherical cap
// ∂B_r ∩ V, whose moments follow from its boundary, arcs of the circles where the clipped
// triangles' planes meet the sphere (Stokes' theorem and Gauss–Bonnet). For a smooth surface the
// covariance of V has the eigenvalues (principal frame at p, r -> 0)
//
//   λ1 = 2π/15 r^5 − π/48 (3 κ1 + κ2) r^6 + O(r^7)   (along e1)
//   λ2 = 2π/15 r^5 − π/48 (κ1 + 3 κ2) r^6 + O(r^7)   (along e2)
//   λ3 = 19π/480 r^5 − 9π/512 (κ1 + κ2) r^6 + O(r^7) (along the normal)
//
// so κ1 = 6 (λ2 − 3 λ1) / (π r^6) + 8 / (5 r) and κ2 = 6 (λ1 − 3 λ2) / (π r^6) + 8 / (5 r), and
// the eigenvectors are the principal directions and the normal (derivation and the measured
// check of the constants: Documentation/curvature.md).
//
// The covariance of the surface patch B_r(p) ∩ S alone is not enough: it depends on κ1², κ2²
// only (no sign, no direction where κ1 = −κ2), which is why the thesis uses the ball
// neighbourhood. The Patch domain (the default) integrates over the same exactly clipped patch
// but fits an area-weighted least-squares polynomial to it instead, which keeps the signs and,
// unlike V, tolerates noise and patches cut by the boundary.
//
// V is defined where the surface closes off the ball: on closed meshes and, on open ones,
// wherever the ball does not reach the boundary. Elsewhere (vertices within r of the boundary)
// the Ball domain falls back to the Patch estimate (flag kFallback; kNearBoundary marks every
// vertex whose ball reaches the boundary).
#pragma once

#include "Curvature/CurvatureField.h"
#include "Curvature/CurvatureOptions.h"
#include "Support/Progress.h"

namespace pqmesh
{

/// Estimates the curvature tensor of every referenced vertex. Normals: the covariance's normal
/// eigenvector (Ball) or the fitted polynomial's (Patch), oriented like `vertexNormals`.
/// Diagnostic: the number of triangles in the patch; with several Scales, the selected radius.
/// Throws InputError for a radius that is not positive and finite or bad multi-scale options.
CurvatureField EstimateCurvatureByIntegralInvariants(const TriangleMesh& mesh,
  const Points& vertexNormals, const IntegralInvariantOptions& options = {});

/// The exact moments of the ball neighbourhood at vertex v (see above), relative to the vertex:
/// volume, first moment ∫ x dV and second moment ∫ x x^T dV.
struct BallMoments
{
  double Volume = 0;
  Eigen::Vector3d First = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Second = Eigen::Matrix3d::Zero();
  /// Faces of the patch.
  Index NumFaces = 0;
  /// False when the ball reaches the mesh boundary (V is then not defined).
  bool Closed = false;
};

/// Computes BallMoments for vertex v and radius r (exposed for tests).
BallMoments ComputeBallMoments(const TriangleMesh& mesh, Index v, double r);

} // namespace pqmesh
