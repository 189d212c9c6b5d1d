#include "Planarization/PlanarityConstraints.h"

#include <cmath>

namespace pqmesh
{
namespace planarization
{

Matrix3 Cross(const Vector3& v)
{
  Matrix3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

double DiagonalScale(const std::array<Vector3, 4>& x)
{
  const Vector3 d1 = x[2] - x[0];
  const Vector3 d2 = x[3] - x[1];
  return d1.cross(d2).norm() * 0.5 * (d1.norm() + d2.norm());
}

void EvaluateDiagonal(const std::array<Vector3, 4>& x, double scale, ConstraintValue& out)
{
  const Vector3 d1 = x[2] - x[0];
  const Vector3 d2 = x[3] - x[1];
  const Vector3 e = x[1] - x[0];
  const double inv = 1.0 / scale;
  out.Value = d1.cross(d2).dot(e) * inv;
  const std::array<Vector3, 3> partial = { d2.cross(e) * inv, e.cross(d1) * inv,
    d1.cross(d2) * inv };
  for (int a = 0; a < 4; ++a)
  {
    out.Gradient[a] =
      kLinear[0][a] * partial[0] + kLinear[1][a] * partial[1] + kLinear[2][a] * partial[2];
  }
}

CornerHessian DiagonalHessian(const std::array<Vector3, 4>& x, double scale)
{
  const Vector3 d1 = x[2] - x[0];
  const Vector3 d2 = x[3] - x[1];
  const Vector3 e = x[1] - x[0];
  const double inv = 1.0 / scale;
  CornerHessian out;
  // Second derivatives in (d1, d2, e): the off-diagonal blocks of a triple product.
  std::array<std::array<Matrix3, 3>, 3> h;
  h[0][0] = h[1][1] = h[2][2] = Matrix3::Zero();
  h[0][1] = -Cross(e) * inv;
  h[0][2] = Cross(d2) * inv;
  h[1][2] = -Cross(d1) * inv;
  h[1][0] = h[0][1].transpose();
  h[2][0] = h[0][2].transpose();
  h[2][1] = h[1][2].transpose();
  for (int a = 0; a < 4; ++a)
  {
    for (int b = 0; b < 4; ++b)
    {
      Matrix3 block = Matrix3::Zero();
      for (int p = 0; p < 3; ++p)
      {
        for (int q = 0; q < 3; ++q)
        {
          const int coefficient = kLinear[p][a] * kLinear[q][b];
          if (coefficient != 0)
          {
            block += coefficient * h[p][q];
          }
        }
      }
      out[a][b] = block;
    }
  }
  return out;
}

// AngleSum: c = Σ α_i − 2π, α_i in [0, π] between the edges at corner i (4.27, 4.28).
void EvaluateAngleSum(const std::array<Vector3, 4>& x, ConstraintValue& out)
{
  out.Value = -2.0 * M_PI;
  for (auto& g : out.Gradient)
  {
    g.setZero();
  }
  for (int i = 0; i < 4; ++i)
  {
    const int prev = (i + 3) % 4;
    const int next = (i + 1) % 4;
    const Vector3 u = x[prev] - x[i];
    const Vector3 w = x[next] - x[i];
    const Vector3 n = u.cross(w);
    const double nn = n.norm();
    out.Value += std::atan2(nn, u.dot(w));
    if (nn == 0.0)
    {
      continue; // a straight or folded corner: no direction to move it by
    }
    const Vector3 unit = n / nn;
    // Turning u towards w closes the angle, turning w away from u opens it.
    const Vector3 du = -unit.cross(u) / u.squaredNorm();
    const Vector3 dw = unit.cross(w) / w.squaredNorm();
    out.Gradient[prev] += du;
    out.Gradient[next] += dw;
    out.Gradient[i] -= du + dw;
  }
}

// Convexity of a corner (a, t, b) of a face with normal n (frozen): s = n·(u × w) / (|u| |w|)
// with u = t − a, w = b − t, the sine of its turning angle, negative where it is reflex. It does
// not depend on the edges' lengths, so shortening an edge never looks like a repair; 0 (and no
// gradient) for a collapsed edge.
double CornerTurn(const Vector3& a, const Vector3& t, const Vector3& b, const Vector3& normal,
  std::array<Vector3, 3>* gradient)
{
  const Vector3 u = t - a;
  const Vector3 w = b - t;
  const double lu2 = u.squaredNorm();
  const double lw2 = w.squaredNorm();
  if (!(lu2 > 0 && lw2 > 0))
  {
    if (gradient)
    {
      gradient->fill(Vector3::Zero());
    }
    return 0.0;
  }
  const double scale = std::sqrt(lu2 * lw2);
  const double turn = normal.dot(u.cross(w)) / scale;
  if (gradient)
  {
    const Vector3 du = w.cross(normal) / scale - turn * u / lu2;
    const Vector3 dw = normal.cross(u) / scale - turn * w / lw2;
    (*gradient)[0] = -du;
    (*gradient)[1] = du - dw;
    (*gradient)[2] = dw;
  }
  return turn;
}

} // namespace planarization
} // namespace pqmesh
