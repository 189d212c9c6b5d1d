// Cutting polygons into convex quads and triangles, in 2D (counter-clockwise corners): stage
// 5's last repair (QuadRepairs.cxx), for faces that no planar convex panel could have.
#pragma once

#include "Support/Types.h"

#include <Eigen/Core>

#include <vector>

namespace pqmesh
{
namespace quads
{

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
  const Eigen::Vector2d& d);

bool Inside2(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q);

/// Smallest interior angle of a convex polygon, or -1 if it is not strictly convex.
double ConvexMinimumAngle(const std::vector<Eigen::Vector2d>& poly);

/// Whether no corner of `poly` turns against it by more than kStraightCornerSine: corners that are
/// straight but for a little (T-junctions) stage 6 keeps convex, reflex ones it cannot.
bool NearlyConvex(const std::vector<Eigen::Vector2d>& poly);

/// Whether the diagonal (i, j) of `poly` runs inside it.
bool DiagonalInside(const std::vector<Eigen::Vector2d>& poly, std::size_t i, std::size_t j);

/// Cuts `corners` (indices into `uv`) into convex quads and triangles, appended to `out`.
void CutConvex(const std::vector<Eigen::Vector2d>& uv, std::vector<Index> corners,
  std::vector<std::vector<Index>>& out);

} // namespace quads
} // namespace pqmesh
