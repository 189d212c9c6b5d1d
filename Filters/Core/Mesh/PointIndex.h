// A spatial index on points for radius and nearest-neighbour queries (a k-d tree, nanoflann).
#pragma once

#include "Support/Types.h"

#include <memory>
#include <vector>

namespace pqmesh
{

/// A point found by a query and its (Euclidean, not squared) distance to the query point.
struct Neighbor
{
  Index Id = kInvalidIndex;
  double Distance = 0.0;
};

/// Built once in O(N log N); queries are const and may run concurrently from several threads.
/// Results are ordered by distance, ties by index, so they do not depend on the tree's layout.
class PointIndex
{
public:
  /// Indexes a copy of `points` (3×N).
  explicit PointIndex(Points points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  Index NumPoints() const;
  /// Every point within `radius` of `query` (distance <= radius), nearest first.
  std::vector<Neighbor> WithinRadius(const Eigen::Vector3d& query, double radius) const;
  /// The `k` nearest points (fewer if there are fewer points), nearest first.
  std::vector<Neighbor> Nearest(const Eigen::Vector3d& query, std::size_t k) const;
  /// The nearest point; kInvalidIndex when the index is empty.
  Neighbor Nearest(const Eigen::Vector3d& query) const;

private:
  struct Tree;
  std::unique_ptr<Tree> Impl;
};

} // namespace pqmesh
