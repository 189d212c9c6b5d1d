// The planarity constraints of stage 6 (thesis 4.3) on four corners, and the convexity of a
// corner: values, gradients and (diagonal distance) Hessians, in closed form.
#pragma once

#include "Support/Types.h"

#include <Eigen/Geometry>

#include <array>

namespace pqmesh
{
namespace planarization
{

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

/// The cross-product matrix of `v`: Cross(v) w = v × w.
Matrix3 Cross(const Vector3& v);

/// A planarity constraint on four corners (a quad, or a sub-quad of an n-gon).
struct Constraint
{
  std::array<Index, 4> Corners;
};

/// A corner (a, t, b) of a face.
struct FaceCorner
{
  std::array<Index, 3> Corners;
  Index Face;
};

struct ConstraintValue
{
  double Value = 0;
  std::array<Vector3, 4> Gradient;
};

using CornerHessian = std::array<std::array<Matrix3, 4>, 4>;

// DiagonalDistance: c = (d1 × d2)·e / s with d1 = x2 − x0, d2 = x3 − x1, e = x1 − x0 and the
// scale s = |d1 × d2| · (|d1| + |d2|)/2 taken at `frozen`, so that c is a cubic polynomial of
// the coordinates and equals the signed Planarity where x = frozen.
constexpr int kLinear[3][4] = { { -1, 0, 1, 0 }, { 0, -1, 0, 1 }, { -1, 1, 0, 0 } };

double DiagonalScale(const std::array<Vector3, 4>& x);

void EvaluateDiagonal(const std::array<Vector3, 4>& x, double scale, ConstraintValue& out);

CornerHessian DiagonalHessian(const std::array<Vector3, 4>& x, double scale);

// AngleSum: c = Σ α_i − 2π, α_i in [0, π] between the edges at corner i (4.27, 4.28).
void EvaluateAngleSum(const std::array<Vector3, 4>& x, ConstraintValue& out);

// Convexity of a corner (a, t, b) of a face with normal n (frozen): s = n·(u × w) / (|u| |w|)
// with u = t − a, w = b − t, the sine of its turning angle, negative where it is reflex. It does
// not depend on the edges' lengths, so shortening an edge never looks like a repair; 0 (and no
// gradient) for a collapsed edge.
double CornerTurn(const Vector3& a, const Vector3& t, const Vector3& b, const Vector3& normal,
  std::array<Vector3, 3>* gradient);

} // namespace planarization
} // namespace pqmesh
