// Real spherical harmonics (thesis 5.2.1, 5.2.2, 6.2, 6.3): the representation of a relative
// sphere's support function that can approximate any smooth convex R and is evaluated fast
// enough for interactive design.
//
// Convention (orthonormal, no Condon–Shortley phase, thesis 5.15–5.17):
//   Y_l^m(θ, φ) = C_l^m P_l^m(cos θ) cos(mφ)       0 ≤ m ≤ l
//   Y_l^m(θ, φ) = C_l^|m| P_l^|m|(cos θ) sin(|m|φ)  −l ≤ m < 0
// with n = (sin θ cos φ, sin θ sin φ, cos θ), the usual spherical coordinates. The thesis'
// parameterisation 5.10 swaps x and y (n = (sin θ sin φ, sin θ cos φ, cos θ)); pqmesh follows
// the convention of other spherical-harmonics software so that coefficient files can be shared.
// Y_1^-1, Y_1^0, Y_1^1 are √(3/4π) times y, z, x. Coefficients are stored degree by degree,
// h_l^m at index l(l + 1) + m.
#pragma once

#include "Relative/RelativeSphereOptions.h"

#include "Relative/RelativeSphere.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace pqmesh
{

/// The coefficients h_l^m of a real spherical-harmonic expansion up to a degree.
class SphericalHarmonicCoefficients
{
public:
  /// All zero. Throws InputError unless 0 ≤ degree ≤ kMaxDegree.
  explicit SphericalHarmonicCoefficients(int degree = 0);

  /// The highest degree pqmesh evaluates. The Legendre recurrences stay accurate far beyond
  /// it; the limit is the rotation into the pole frame (SphericalHarmonicRotation.h), whose
  /// round-off grows with the degree: its blocks are orthogonal to 5e-10 at degree 80, 7e-8 at
  /// 100 and 3e-4 at 140.
  static constexpr int kMaxDegree = kMaxSphericalHarmonicDegree;

  static std::size_t Count(int degree)
  {
    return static_cast<std::size_t>((degree + 1) * (degree + 1));
  }
  static std::size_t Index(int l, int m) { return static_cast<std::size_t>(l * (l + 1) + m); }

  int Degree() const { return MaxDegree; }
  double operator()(int l, int m) const { return Values[Index(l, m)]; }
  double& operator()(int l, int m) { return Values[Index(l, m)]; }

  /// All coefficients, index l(l + 1) + m.
  Eigen::VectorXd Values;

private:
  int MaxDegree;
};

/// Y_l^m(n) for every 0 ≤ l ≤ degree, index l(l + 1) + m, at the unit vector n (valid at the
/// poles). The direct evaluation: tests, fitting and the umbilic prescription use it.
Eigen::VectorXd EvaluateSphericalHarmonics(int degree, const Eigen::Vector3d& n);

/// The projection of f onto the spherical harmonics up to `degree` (5.18), by a product
/// quadrature on the sphere: Gauss–Legendre in cos θ and equispaced φ, exact for the
/// integrands of any f of degree ≤ quadratureDegree − degree, so a band-limited f is recovered
/// to round-off (thesis 6.2 uses the equiangular grid of a discrete spherical-harmonic
/// transform for the same purpose). quadratureDegree 0 means 4 × degree + 8, which keeps the
/// aliasing of a smooth, non-band-limited f far below its truncation error. f is sampled at
/// unit normals, from several threads at once. Throws InputError for a degree out of range or
/// a negative quadrature degree, NumericalError if f is not finite at a sample.
SphericalHarmonicCoefficients FitSphericalHarmonics(
  const std::function<double(const Eigen::Vector3d&)>& function, int degree,
  int quadratureDegree = 0);

/// The support function of `sphere` (its rotation included) projected onto degree `degree`.
SphericalHarmonicCoefficients FitSphericalHarmonics(
  const RelativeSphere& sphere, int degree, int quadratureDegree = 0);

/// h̃, y(n) = ∇h̃ and dν⁻¹ = ∇²h̃ of the support function h = Σ h_l^m Y_l^m (remark 5.7), at
/// the cost of one pass over the coefficients per normal: the normalised associated Legendre
/// functions by their three-term recurrence in l, ∂θ by 5.23 (normalised), ∂θθ from Legendre's
/// equation (equivalent to 5.25, one recurrence fewer), cos mφ and sin mφ by rotation, never a
/// trigonometric call. The formulas divide by sin θ (5.12, 5.13), so a normal within 45° of the
/// z axis is evaluated in a second frame, turned 90° about x, with coefficients rotated once at
/// construction (thesis 6.3): sin θ ≥ 1/√2 in the frame used, and the result is as accurate at
/// the poles as anywhere.
class SphericalHarmonicSupport
{
public:
  explicit SphericalHarmonicSupport(const SphericalHarmonicCoefficients& coefficients);

  /// At the unit normal n (normalised first).
  SupportSample Evaluate(const Eigen::Vector3d& n) const;

  const SphericalHarmonicCoefficients& Coefficients() const { return Original; }

private:
  /// Per (l, m), m-major (m = 0 … L, l = m … L): the recurrence's factors and the frame's
  /// cosine and sine coefficients, the latter also times l(l + 1) for Legendre's equation.
  struct Term
  {
    double A, B, F; ///< P_l = A (x P_{l−1} − B P_{l−2}); ∂θ P_l = (l x P_l − F P_{l−1}) / s
    double Cos, Sin;           ///< h_l^m, h_l^−m
    double CosEigen, SinEigen; ///< times l(l + 1)
  };
  SupportSample EvaluateInFrame(const Eigen::Vector3d& m, const std::vector<Term>& terms) const;
  static std::vector<Term> BuildTerms(const SphericalHarmonicCoefficients& coefficients);

  SphericalHarmonicCoefficients Original;
  int Degree;
  std::vector<Term> Terms;             ///< the original frame
  std::vector<Term> PoleTerms;         ///< the frame turned 90° about x: m = G n
  std::vector<double> DiagonalFactors; ///< P_m^m = DiagonalFactors[m] s P_{m−1}^{m−1}
};

/// dν⁻¹ = ∇²Ỹ (tangential, 3×3) of every basis function Y_l^m at a unit normal, index
/// l(l + 1) + m: the linear map from coefficients to dν⁻¹ that prescribing umbilics needs. One
/// pass of the recurrences per normal, plus, within 45° of the z axis, the pole frame's
/// rotation blocks applied to the (2l + 1) maps of each degree: O(L³) per normal.
class SphericalHarmonicBasis
{
public:
  explicit SphericalHarmonicBasis(int degree);
  int Degree() const { return MaxDegree; }
  void Evaluate(const Eigen::Vector3d& n, std::vector<Eigen::Matrix3d>& maps) const;

private:
  void EvaluateInFrame(const Eigen::Vector3d& n, std::vector<Eigen::Matrix3d>& maps) const;
  int MaxDegree;
  std::vector<Eigen::MatrixXd> PoleBlocks; ///< D_l of the pole frame
};

/// Corollary 5.6 (d = 3) for h = r0 + g with r0 = h_0^0 Y_0^0: if
/// 54 |D_ij g(p)| + 27√2 |D_i g(p)| + |g(p)| < r0 for all p, i, j (D: the derivatives of
/// g(x/|x|) at p), then h is the support function of a convex surface. Evaluated exactly at
/// a Fibonacci set of normals; a sufficient condition, far from necessary (an ellipsoid with
/// axes 1.1, 1, 1 fails it), reported beside the direct test of the principal radii.
struct PerturbationCondition
{
  double Radius = 0;  ///< r0
  double Largest = 0; ///< the largest left-hand side seen
  Eigen::Vector3d LargestNormal = Eigen::Vector3d::UnitZ();
  bool Holds() const { return Largest < Radius; }
};
PerturbationCondition EvaluatePerturbationCondition(
  const SphericalHarmonicCoefficients& coefficients, int samples = 20000);

} // namespace pqmesh
