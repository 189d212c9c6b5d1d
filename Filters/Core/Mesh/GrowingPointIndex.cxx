#include "Mesh/GrowingPointIndex.h"

// nanoflann 1.4's dynamic index copies default-constructed trees whose bounding box is set
// only when they are built; GCC warns about the copy (a false positive: it is never read).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pqmesh
{

namespace
{
// nanoflann's view of the points; the trees hold ids into it, so it may reallocate.
struct GrowingCloud
{
  std::vector<Eigen::Vector3d> Data;
  std::size_t kdtree_get_point_count() const { return Data.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const
  {
    return Data[i][static_cast<Eigen::Index>(dim)];
  }
  template<class Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false;
  }
};

// A result set that stops at the first accepted point within the radius: afterwards its worst
// distance is negative, so the remaining trees are pruned at their roots.
struct FirstAccepted
{
  using DistanceType = double;
  using IndexType = std::size_t;
  double Squared;
  const std::vector<char>& Removed;
  const std::function<bool(Index, double)>& Accept;
  bool Found = false;

  bool full() const { return true; }
  double worstDist() const { return Found ? -1.0 : Squared; }
  bool addPoint(double squared, std::size_t id)
  {
    if (Found || squared > Squared || Removed[id])
    {
      return !Found;
    }
    if (!Accept || Accept(static_cast<Index>(id), std::sqrt(squared)))
    {
      Found = true;
      return false;
    }
    return true;
  }
};

using DynamicTree =
  nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, GrowingCloud>,
    GrowingCloud, 3>;
} // namespace

struct GrowingPointIndex::Forest
{
  Forest()
    : Trees(3, Cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16))
  {
  }
  GrowingCloud Cloud;
  DynamicTree Trees;
  std::vector<char> Removed;
  Index NumPresent = 0;
};

GrowingPointIndex::GrowingPointIndex()
  : Impl(std::make_unique<Forest>())
{
}

GrowingPointIndex::~GrowingPointIndex() = default;
GrowingPointIndex::GrowingPointIndex(GrowingPointIndex&&) noexcept = default;
GrowingPointIndex& GrowingPointIndex::operator=(GrowingPointIndex&&) noexcept = default;

Index GrowingPointIndex::Add(const Eigen::Vector3d& point)
{
  const std::size_t id = Impl->Cloud.Data.size();
  Impl->Cloud.Data.push_back(point);
  Impl->Removed.push_back(0);
  Impl->Trees.addPoints(id, id);
  ++Impl->NumPresent;
  return static_cast<Index>(id);
}

void GrowingPointIndex::Remove(Index id)
{
  if (id < 0 || id >= NumIds() || Impl->Removed[static_cast<std::size_t>(id)])
  {
    return;
  }
  Impl->Removed[static_cast<std::size_t>(id)] = 1;
  Impl->Trees.removePoint(static_cast<std::size_t>(id));
  --Impl->NumPresent;
}

Index GrowingPointIndex::NumIds() const
{
  return static_cast<Index>(Impl->Cloud.Data.size());
}

Eigen::Vector3d GrowingPointIndex::Point(Index id) const
{
  return Impl->Cloud.Data[static_cast<std::size_t>(id)];
}

std::vector<Neighbor> GrowingPointIndex::WithinRadius(
  const Eigen::Vector3d& query, double radius) const
{
  std::vector<Neighbor> found;
  if (Impl->NumPresent == 0 || !(radius >= 0))
  {
    return found;
  }
  std::vector<std::pair<std::size_t, double>> matches;
  // Squared distances strictly below the bound are kept: search a hair wider.
  nanoflann::RadiusResultSet<double, std::size_t> results(
    radius * radius * (1 + 1e-12) + 1e-300, matches);
  Impl->Trees.findNeighbors(results, query.data(), nanoflann::SearchParams());
  found.reserve(matches.size());
  for (const auto& [id, squared] : matches)
  {
    const double distance = std::sqrt(squared);
    if (distance <= radius && !Impl->Removed[id])
    {
      found.push_back({ static_cast<Index>(id), distance });
    }
  }
  std::sort(found.begin(), found.end(),
    [](const Neighbor& a, const Neighbor& b)
    { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Id < b.Id); });
  return found;
}

bool GrowingPointIndex::AnyWithin(const Eigen::Vector3d& query, double radius,
  const std::function<bool(Index id, double distance)>& accept) const
{
  if (Impl->NumPresent == 0 || !(radius >= 0))
  {
    return false;
  }
  // The leaves keep squared distances strictly below the bound: search a hair wider.
  FirstAccepted results{ radius * radius * (1 + 1e-12) + 1e-300, Impl->Removed, accept };
  Impl->Trees.findNeighbors(results, query.data(), nanoflann::SearchParams());
  return results.Found;
}

Neighbor GrowingPointIndex::Nearest(const Eigen::Vector3d& query) const
{
  Neighbor best{ kInvalidIndex, std::numeric_limits<double>::infinity() };
  if (Impl->NumPresent == 0)
  {
    return best;
  }
  std::size_t id = 0;
  double squared = 0;
  nanoflann::KNNResultSet<double, std::size_t> results(1);
  results.init(&id, &squared);
  Impl->Trees.findNeighbors(results, query.data(), nanoflann::SearchParams());
  if (results.size() == 1)
  {
    best = { static_cast<Index>(id), std::sqrt(squared) };
  }
  return best;
}

} // namespace pqmesh
