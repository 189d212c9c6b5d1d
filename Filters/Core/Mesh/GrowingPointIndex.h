// A spatial index on points that grows (and shrinks) while it is queried: the samples of
// curvature lines as they are traced (a forest of k-d trees, nanoflann's dynamic index).
#pragma once

#include "Mesh/PointIndex.h"

#include <functional>
#include <memory>

namespace pqmesh
{

/// Add() is amortised O(log N); queries are O(log² N + answer). Const queries may run
/// concurrently with each other (nanoflann's searches keep their state on the stack), not with
/// Add() or Remove(). Removed points keep their ids
/// (ids are never reused). Results are ordered by distance, ties by id, so they do not depend
/// on the trees' layout.
class GrowingPointIndex
{
public:
  GrowingPointIndex();
  ~GrowingPointIndex();
  GrowingPointIndex(GrowingPointIndex&&) noexcept;
  GrowingPointIndex& operator=(GrowingPointIndex&&) noexcept;

  /// Adds a point; returns its id (0, 1, 2, ... in the order of addition).
  Index Add(const Eigen::Vector3d& point);
  /// Removes point `id` from the answers of later queries.
  void Remove(Index id);
  /// The number of ids handed out (removed points included).
  Index NumIds() const;
  Eigen::Vector3d Point(Index id) const;

  /// Every present point within `radius` of `query` (distance <= radius), nearest first.
  std::vector<Neighbor> WithinRadius(const Eigen::Vector3d& query, double radius) const;
  /// The nearest present point; Id kInvalidIndex when there is none.
  Neighbor Nearest(const Eigen::Vector3d& query) const;
  /// Whether some present point within `radius` of `query` passes `accept(id, distance)`
  /// (always, without one). The search stops at the first that does: no sorting, no
  /// allocation; which point that is depends only on the order of the additions.
  bool AnyWithin(const Eigen::Vector3d& query, double radius,
    const std::function<bool(Index id, double distance)>& accept = {}) const;

private:
  struct Forest;
  std::unique_ptr<Forest> Impl;
};

} // namespace pqmesh
