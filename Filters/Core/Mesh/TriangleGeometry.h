// Small geometric queries on single triangles.
#pragma once

#include <Eigen/Core>

namespace pqmesh
{

/// Barycentric coordinates (summing to 1, each in [0, 1]) of the point of triangle (a, b, c)
/// closest to p. A degenerate triangle gives the closest point of its longest edge.
Eigen::Vector3d ClosestPointBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

} // namespace pqmesh
