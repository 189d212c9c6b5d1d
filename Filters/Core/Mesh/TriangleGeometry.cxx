#include "Mesh/TriangleGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace pqmesh
{
namespace
{

// Parameter in [0, 1] of the point of segment (a, b) closest to p.
double SegmentParameter(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  return length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
}

} // namespace

Eigen::Vector3d ClosestPointBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d normal = ab.cross(ac);
  const double area2 = normal.squaredNorm();
  const double scale2 = std::max({ ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm() });
  if (area2 > 1e-24 * scale2 * scale2)
  {
    // Barycentric coordinates of p's projection onto the plane: inside, it is the answer.
    const Eigen::Vector3d ap = p - a;
    const double u = ap.cross(ac).dot(normal) / area2; // weight of b
    const double v = ab.cross(ap).dot(normal) / area2; // weight of c
    if (u >= 0 && v >= 0 && u + v <= 1)
    {
      return { 1 - u - v, u, v };
    }
  }
  // Outside (or degenerate): the closest point lies on an edge.
  const double tab = SegmentParameter(p, a, b);
  const double tbc = SegmentParameter(p, b, c);
  const double tca = SegmentParameter(p, c, a);
  const Eigen::Vector3d candidates[3] = { { 1 - tab, tab, 0 }, { 0, 1 - tbc, tbc },
    { tca, 0, 1 - tca } };
  Eigen::Vector3d best = candidates[0];
  double bestDistance = -1;
  for (const Eigen::Vector3d& w : candidates)
  {
    const double distance = (w[0] * a + w[1] * b + w[2] * c - p).squaredNorm();
    if (bestDistance < 0 || distance < bestDistance)
    {
      bestDistance = distance;
      best = w;
    }
  }
  return best;
}

} // namespace pqmesh
