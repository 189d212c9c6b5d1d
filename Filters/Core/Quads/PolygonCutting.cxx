#include "Quads/PolygonCutting.h"

#include "Mesh/PolygonQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pqmesh
{
namespace quads
{

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
  const Eigen::Vector2d& d)
{
  const double d1 = Cross2(b - a, c - a);
  const double d2 = Cross2(b - a, d - a);
  const double d3 = Cross2(d - c, a - c);
  const double d4 = Cross2(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool Inside2(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q)
{
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
  {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
    {
      inside = !inside;
    }
  }
  return inside;
}

double ConvexMinimumAngle(const std::vector<Eigen::Vector2d>& poly)
{
  double smallest = M_PI;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d u = poly[(i + n - 1) % n] - poly[i];
    const Eigen::Vector2d v = poly[(i + 1) % n] - poly[i];
    if (Cross2(v, u) <= 0.0)
    {
      return -1.0;
    }
    smallest = std::min(smallest, std::atan2(Cross2(v, u), u.dot(v)));
  }
  return smallest;
}

bool NearlyConvex(const std::vector<Eigen::Vector2d>& poly)
{
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d u = poly[i] - poly[(i + n - 1) % n];
    const Eigen::Vector2d w = poly[(i + 1) % n] - poly[i];
    const double cross = Cross2(u, w);
    // Straight means nearly going on: a corner that turns back on itself (a spike) is reflex.
    if (!(cross >= -kStraightCornerSine * u.norm() * w.norm()) || (cross <= 0 && !(u.dot(w) > 0)))
    {
      return false;
    }
  }
  return true;
}

bool DiagonalInside(const std::vector<Eigen::Vector2d>& poly, std::size_t i, std::size_t j)
{
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t l = (k + 1) % n;
    if (k == i || k == j || l == i || l == j)
    {
      continue;
    }
    if (SegmentsCross(poly[i], poly[j], poly[k], poly[l]))
    {
      return false;
    }
  }
  return Inside2(poly, 0.5 * (poly[i] + poly[j]));
}

void CutConvex(const std::vector<Eigen::Vector2d>& uv, std::vector<Index> corners,
  std::vector<std::vector<Index>>& out)
{
  while (true)
  {
    const std::size_t n = corners.size();
    std::vector<Eigen::Vector2d> poly(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      poly[i] = uv[static_cast<std::size_t>(corners[i])];
    }
    if (n <= 3 || (n == 4 && ConvexMinimumAngle(poly) > 0.0))
    {
      out.push_back(corners);
      return;
    }
    // A convex quad cut off by a diagonal, the best-shaped one; else the best ear.
    std::size_t best = n;
    std::size_t size = 0;
    double bestAngle = 0.0;
    for (const std::size_t pieceSize : { std::size_t{ 4 }, std::size_t{ 3 } })
    {
      if (size != 0 || (pieceSize == 4 && n <= 4))
      {
        continue;
      }
      for (std::size_t i = 0; i < n; ++i)
      {
        std::vector<Eigen::Vector2d> piece;
        for (std::size_t k = 0; k < pieceSize; ++k)
        {
          piece.push_back(poly[(i + k) % n]);
        }
        const double angle = ConvexMinimumAngle(piece);
        if (angle > bestAngle && DiagonalInside(poly, i, (i + pieceSize - 1) % n))
        {
          best = i;
          bestAngle = angle;
          size = pieceSize;
        }
      }
    }
    if (size == 0)
    {
      // Degenerate (collinear corners): a fan.
      for (std::size_t i = 1; i + 1 < n; ++i)
      {
        out.push_back({ corners[0], corners[i], corners[i + 1] });
      }
      return;
    }
    std::vector<Index> piece;
    for (std::size_t k = 0; k < size; ++k)
    {
      piece.push_back(corners[(best + k) % n]);
    }
    out.push_back(piece);
    std::vector<Index> rest;
    for (std::size_t k = size - 1; k <= n; ++k)
    {
      rest.push_back(corners[(best + k) % n]);
    }
    corners = std::move(rest);
  }
}

} // namespace quads
} // namespace pqmesh
