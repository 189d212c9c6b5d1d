#include "Relative/SphericalHarmonicRotation.h"

#include "Support/Error.h"

#include <Eigen/LU>

#include <cmath>

namespace pqmesh
{
namespace
{

/// A (2l + 1)-square matrix indexed by orders −l … l.
class OrderMatrix
{
public:
  OrderMatrix(Eigen::MatrixXd& matrix, int degree)
    : Matrix(matrix)
    , Degree(degree)
  {
  }
  double operator()(int m, int n) const { return Matrix(m + Degree, n + Degree); }

private:
  const Eigen::MatrixXd& Matrix;
  int Degree;
};

/// Ivanic and Ruedenberg's auxiliary function P (table 2 of the 1996 paper).
double AuxiliaryP(int i, int l, int a, int b, const OrderMatrix& first, const OrderMatrix& previous)
{
  if (b == l)
  {
    return first(i, 1) * previous(a, l - 1) - first(i, -1) * previous(a, -l + 1);
  }
  if (b == -l)
  {
    return first(i, 1) * previous(a, -l + 1) + first(i, -1) * previous(a, l - 1);
  }
  return first(i, 0) * previous(a, b);
}

} // namespace

std::vector<Eigen::MatrixXd> SphericalHarmonicRotationMatrices(
  const Eigen::Matrix3d& rotation, int degree)
{
  if (!rotation.allFinite() ||
      !(rotation.transpose() * rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      !(std::abs(rotation.determinant() - 1) < 1e-9))
  {
    throw InputError("the spherical-harmonic rotation is not a rotation matrix");
  }
  std::vector<Eigen::MatrixXd> blocks;
  blocks.reserve(static_cast<std::size_t>(degree + 1));
  blocks.push_back(Eigen::MatrixXd::Identity(1, 1));
  if (degree < 1)
  {
    return blocks;
  }
  // Orders −1, 0, 1 are the coordinates y, z, x.
  const int axis[3] = { 1, 2, 0 };
  Eigen::MatrixXd first(3, 3);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      first(i, j) = rotation(axis[i], axis[j]);
    }
  }
  blocks.push_back(first);
  const OrderMatrix r1(blocks[1], 1);
  for (int l = 2; l <= degree; ++l)
  {
    Eigen::MatrixXd current(2 * l + 1, 2 * l + 1);
    const OrderMatrix previous(blocks[static_cast<std::size_t>(l - 1)], l - 1);
    for (int m = -l; m <= l; ++m)
    {
      const int am = std::abs(m);
      for (int n = -l; n <= l; ++n)
      {
        const double d = std::abs(n) < l ? double(l + n) * (l - n) : 2.0 * l * (2 * l - 1);
        const double u = std::sqrt(double(l + m) * (l - m) / d);
        const double v = 0.5 * std::sqrt((m == 0 ? 2.0 : 1.0) * (l + am - 1) * (l + am) / d) *
                         (m == 0 ? -1.0 : 1.0);
        const double w = m == 0 ? 0.0 : -0.5 * std::sqrt(double(l - am - 1) * (l - am) / d);
        double value = 0;
        if (u != 0)
        {
          value += u * AuxiliaryP(0, l, m, n, r1, previous);
        }
        if (v != 0)
        {
          double term;
          if (m == 0)
          {
            term = AuxiliaryP(1, l, 1, n, r1, previous) + AuxiliaryP(-1, l, -1, n, r1, previous);
          }
          else if (m > 0)
          {
            term = AuxiliaryP(1, l, m - 1, n, r1, previous) * (m == 1 ? std::sqrt(2.0) : 1.0) -
                   (m == 1 ? 0.0 : AuxiliaryP(-1, l, -m + 1, n, r1, previous));
          }
          else
          {
            term = (m == -1 ? 0.0 : AuxiliaryP(1, l, m + 1, n, r1, previous)) +
                   AuxiliaryP(-1, l, -m - 1, n, r1, previous) * (m == -1 ? std::sqrt(2.0) : 1.0);
          }
          value += v * term;
        }
        if (w != 0)
        {
          const double term = m > 0 ? AuxiliaryP(1, l, m + 1, n, r1, previous) +
                                        AuxiliaryP(-1, l, -m - 1, n, r1, previous)
                                    : AuxiliaryP(1, l, m - 1, n, r1, previous) -
                                        AuxiliaryP(-1, l, -m + 1, n, r1, previous);
          value += w * term;
        }
        current(m + l, n + l) = value;
      }
    }
    blocks.push_back(std::move(current));
  }
  return blocks;
}

SphericalHarmonicCoefficients RotateSphericalHarmonics(
  const SphericalHarmonicCoefficients& coefficients, const Eigen::Matrix3d& rotation)
{
  const int degree = coefficients.Degree();
  const std::vector<Eigen::MatrixXd> blocks = SphericalHarmonicRotationMatrices(rotation, degree);
  SphericalHarmonicCoefficients rotated(degree);
  for (int l = 0; l <= degree; ++l)
  {
    const auto start = static_cast<Eigen::Index>(l * l);
    rotated.Values.segment(start, 2 * l + 1) =
      blocks[static_cast<std::size_t>(l)] * coefficients.Values.segment(start, 2 * l + 1);
  }
  return rotated;
}

} // namespace pqmesh
