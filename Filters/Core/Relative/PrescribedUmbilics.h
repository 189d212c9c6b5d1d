// Prescribing relative umbilics (thesis 5.3): a relative sphere R, as a spherical-harmonic
// support function of degree L, for which given points of S are relative umbilics.
//
// p is a relative umbilic when dν⁻¹(n_p) ∘ dn_p = λ I (5.32) for some λ. In S's principal frame
// at p, dn_p = diag(k1, k2) and dν⁻¹ is the symmetric Y, so the condition is Y = λ diag(1/k1,
// 1/k2): Y12 = 0 and k1 Y11 = k2 Y22. Both are linear and homogeneous in the coefficients h
// (5.33 without the unknown λ, which the thesis fixes instead), two equations per point: A h = 0.
// Degree-1 coefficients translate R and change neither Y nor anything else here, so they are 0.
// The solutions form ker(A), found by an SVD; the mean of h (h_0^0 / √(4π)) is fixed to the
// requested radius, which leaves an affine family h0 + B c.
//
// The thesis chooses from that family by trial and error. Here c maximises R's convexity
// margin, the smallest principal radius of R over a dense set of normals: each radius is the
// smallest eigenvalue of a 2×2 matrix linear in c, a concave function, so the margin is concave
// and its maximum is global. It is found by BFGS on a soft minimum (continuation in its
// sharpness, iterations capped). If the best margin found is not positive, the result says so:
// no strictly convex R of this degree was found (by concavity a better one is unlikely, but the
// margin is maximised at 4,000 sampled normals and the iterations are capped: not a proof). Points
// whose curvatures have opposite signs can never be relative umbilics of a convex R.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Mesh/PointIndex.h"
#include "Mesh/TriangleMesh.h"
#include "Relative/RelativeSphereOptions.h"
#include "Relative/SphericalHarmonics.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pqmesh
{

/// A point of S to become a relative umbilic: its unit normal and principal frame.
struct UmbilicTarget
{
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector2d Curvatures = Eigen::Vector2d::Zero(); ///< k1, k2
  Eigen::Vector3d Direction1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d Direction2 = Eigen::Vector3d::UnitY();
};

struct UmbilicPrescriptionOptions
{
  int Degree = 3;              ///< L, 2 … kMaxPrescribedDegree
  double Radius = 1;           ///< the mean of h (R's size)
  int Samples = 4000;          ///< normals at which the margin is maximised
  int MaximumIterations = 300; ///< BFGS iterations per sharpness step
};

struct UmbilicPrescriptionResult
{
  SphericalHarmonicCoefficients Coefficients;
  /// A basis of the directions h may move in with the points staying umbilic (columns, full
  /// coefficient indexing; the mean radius fixed): ker(A) ∩ {h_0^0 = 0}.
  Eigen::MatrixXd Kernel;
  int Equations = 0;   ///< rows of A (2 per point; 0 for a flat point, where any R will do)
  int Rank = 0;        ///< rank of A
  double Residual = 0; ///< the largest |row of A · h| relative to |h|: round-off when it worked
  /// The smallest principal radius over the samples of the minimum-norm solution h0, before
  /// the margin is maximised (what the thesis' SVD alone gives).
  double MinimumNormRadius = 0;
  /// The smallest principal radius of R (exact, refined: SurveyRelativeSphere), and where.
  double MinimumRadius = 0;
  Eigen::Vector3d MinimumRadiusNormal = Eigen::Vector3d::UnitZ();
  bool Convex() const { return MinimumRadius > 0; }
};

/// The target at a point p on or near `mesh`: the curvature tensor (stage 1's `field`)
/// interpolated linearly at p's projection into the face around p's nearest vertex that
/// contains it (the nearest vertex's tensor if none does). `distance` receives |p − projection|.
UmbilicTarget UmbilicTargetAt(const TriangleMesh& mesh, const CurvatureField& field,
  const PointIndex& vertices, const Eigen::Vector3d& p, double* distance = nullptr);

/// Throws InputError for options out of range or a target that is not finite or whose frame is
/// not orthonormal and tangent; NumericalError when no support function of this degree makes
/// the points umbilic with a positive mean radius (too many points for L: raise the degree).
UmbilicPrescriptionResult PrescribeUmbilics(
  const std::vector<UmbilicTarget>& targets, const UmbilicPrescriptionOptions& options = {});

/// What PrescribeUmbilicsAt found: the prescription, each point's distance to the surface (its
/// projection is used) and a one-line summary.
struct SurfacePrescription
{
  UmbilicPrescriptionResult Result;
  std::vector<double> Distances;
  /// "2 prescribed umbilics at degree 3: 5 free directions, smallest principal radius …"
  std::string Summary;
};

/// Stage 2's prescription as one entry: `points` of S (on or near `mesh`, whose stage-1 tensor
/// is `field`) made relative umbilics by PrescribeUmbilics. Throws InputError for no points, a
/// non-finite one or options out of range, NumericalError when no support function of that
/// degree has the points as umbilics or the best one found is not strictly convex (the message
/// says where R's smallest principal radius is, and what to try).
SurfacePrescription PrescribeUmbilicsAt(const TriangleMesh& mesh, const CurvatureField& field,
  const std::vector<Eigen::Vector3d>& points, const UmbilicPrescriptionOptions& options = {});

} // namespace pqmesh
