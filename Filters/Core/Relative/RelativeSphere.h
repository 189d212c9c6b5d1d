// The relative sphere R (thesis chapter 5): a strictly convex surface that replaces the unit
// sphere as the image of the Gauss map. R is described by its support function h(n), the
// distance of its tangent plane with outward normal n from the origin (5.4). Everything pqmesh
// needs of R follows from the extended, positively 1-homogeneous support function
// h̃(x) = |x| h(x / |x|) (remark 5.4):
//
//   y(n) = ∇h̃(n)                 the point of R with outward normal n (the envelope, 5.9)
//   dν⁻¹(n) = ∇²h̃(n) on T_n S²   the inverse Weingarten map of R at y(n) (5.13)
//
// ∇²h̃(n) n = 0 (h̃'s gradient is 0-homogeneous), so the Euclidean Hessian is already the
// tangential tensor; its eigenvalues are R's principal radii of curvature at y(n), and R is
// strictly convex at n where both are positive.
//
// Representations here: a sphere of radius r (dν⁻¹ = r I: the classical curvature for r = 1),
// an ellipsoid and a superellipsoid (example 5.5), each in its own frame and rotated into the
// world by a rotation Q: h_R(n) = h(Qᵀ n).
#pragma once

#include "Support/Types.h"

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>

namespace pqmesh
{

class SphericalHarmonicCoefficients;

/// The extended support function h̃ at a unit normal, with its gradient y(n) and Hessian dν⁻¹.
struct SupportSample
{
  double Value = 0;
  Eigen::Vector3d Point = Eigen::Vector3d::Zero();             ///< ∇h̃(n) = y(n)
  Eigen::Matrix3d InverseWeingarten = Eigen::Matrix3d::Zero(); ///< ∇²h̃(n), tangential
};

class RelativeSphere
{
public:
  virtual ~RelativeSphere() = default;

  /// The sphere of radius r about the origin: h = r, y(n) = r n, dν⁻¹ = r (I − n nᵀ).
  /// Throws InputError unless r is positive and finite.
  static std::unique_ptr<RelativeSphere> Sphere(double radius = 1.0);
  /// The ellipsoid x²/a² + y²/b² + z²/c² = 1: h̃(x) = sqrt(a²x² + b²y² + c²z²).
  /// Throws InputError unless a, b, c are positive and finite.
  static std::unique_ptr<RelativeSphere> Ellipsoid(double a, double b, double c);
  /// The superellipsoid |x/a|^l + |y/b|^l + |z/c|^l = 1 (l > 1): h̃(x) = ‖(a x, b y, c z)‖_q
  /// with the dual exponent q = l/(l − 1) (example 5.5). For l > 2 its curvature vanishes where
  /// the normal lies in a coordinate plane, so dν⁻¹ grows without bound there (as
  /// |n_i|^(q − 2)); it stays finite (components are taken as at least 1e-150 in size).
  /// Throws InputError unless a, b, c are positive and finite and l > 1 is finite.
  static std::unique_ptr<RelativeSphere> Superellipsoid(double a, double b, double c, double l);

  /// The support function Σ h_l^m Y_l^m (SphericalHarmonics.h), evaluated by
  /// SphericalHarmonicSupport. Whether it is convex is for SurveyRelativeSphere to tell.
  /// Throws InputError if a coefficient is not finite or h_0^0 is not positive.
  static std::unique_ptr<RelativeSphere> SphericalHarmonics(
    const SphericalHarmonicCoefficients& coefficients);

  /// `base` (evaluated in its own world frame) with a rotation of its own: how a costly R
  /// (a mesh with its precomputed curvature) is turned interactively without being rebuilt.
  static std::unique_ptr<RelativeSphere> Sharing(std::shared_ptr<const RelativeSphere> base);

  /// h̃, y and dν⁻¹ at the unit normal n (world frame). Throws InputError for a zero or
  /// non-finite n.
  SupportSample Evaluate(const Eigen::Vector3d& n) const;

  /// The rotation Q from R's own frame into the world (default: identity). Throws InputError
  /// unless Q is a rotation (orthonormal, determinant 1, to 1e-9).
  void SetRotation(const Eigen::Matrix3d& rotation);
  const Eigen::Matrix3d& GetRotation() const { return Rotation; }

  /// "sphere 1", "ellipsoid 2, 1, 1", ...: what the representation is, for messages.
  virtual std::string Describe() const = 0;

protected:
  /// The sample in R's own frame at the unit normal m = Qᵀ n.
  virtual SupportSample EvaluateLocal(const Eigen::Vector3d& m) const = 0;

private:
  Eigen::Matrix3d Rotation = Eigen::Matrix3d::Identity();
};

/// R's principal radii over a dense, deterministic set of normals (a Fibonacci sphere): where
/// R is least convex and how anisotropic it is, evaluated exactly at every sample.
struct RelativeSphereSurvey
{
  std::size_t Samples = 0;
  double MinimumRadius = 0; ///< smallest principal radius seen (≤ 0: not convex)
  Eigen::Vector3d MinimumRadiusNormal = Eigen::Vector3d::UnitZ();
  double MaximumRatio = 1; ///< largest ratio ã of the principal radii
  Eigen::Vector3d MaximumRatioNormal = Eigen::Vector3d::UnitZ();
  /// The smallest angle conjugate directions of R can make, acos((ã − 1)/(ã + 1)) in degrees
  /// (thesis 2.2.3): a bound on the angle between relative principal directions on any S.
  /// 0 where R is not strictly convex.
  double MinimumAngleBound = 90;
};

RelativeSphereSurvey SurveyRelativeSphere(const RelativeSphere& sphere, int samples = 20000);

/// R as a triangle mesh for display and export: a subdivided icosahedron of normals mapped
/// to R by y(n), so the vertex normals are evenly spread (remark after 5.7).
struct RelativeSphereSurface
{
  Points Coordinates;      ///< y(n)
  Points Normals;          ///< n
  Eigen::Matrix2Xd Radii;  ///< R's principal radii at n, ascending
  std::vector<Face> Faces; ///< outward oriented
};
/// `subdivisions` 0 … 8 (20 · 4^s faces). Throws InputError outside that range.
RelativeSphereSurface TessellateRelativeSphere(const RelativeSphere& sphere, int subdivisions = 5);

/// Sample i of `count` nearly uniform, deterministic unit vectors (a Fibonacci sphere).
Eigen::Vector3d FibonacciSphereNormal(std::size_t i, std::size_t count);

/// The rotation by rx, then ry, then rz degrees about the world's x, y and z axes
/// (`--sphere-rotate RX,RY,RZ`).
Eigen::Matrix3d RotationFromDegrees(double rx, double ry, double rz);

/// The angles (rx, ry, rz) in degrees with RotationFromDegrees(rx, ry, rz) == `rotation` (a
/// rotation matrix); ry in [-90, 90], rx and rz in (-180, 180].
Eigen::Vector3d DegreesFromRotation(const Eigen::Matrix3d& rotation);

} // namespace pqmesh
