#include "Mesh/PointIndex.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>

namespace pqmesh
{

namespace
{
// nanoflann's view of the points.
struct PointCloud
{
  Points Data;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(Data.cols()); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const
  {
    return Data(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(i));
  }
  template<class Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false; // let nanoflann compute it
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
  PointCloud, 3, Index>;

void SortByDistance(std::vector<Neighbor>& found)
{
  std::sort(found.begin(), found.end(),
    [](const Neighbor& a, const Neighbor& b)
    { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Id < b.Id); });
}
} // namespace

struct PointIndex::Tree
{
  explicit Tree(Points points)
    : Cloud{ std::move(points) }
    , KdTree(3, Cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16))
  {
    KdTree.buildIndex();
  }
  PointCloud Cloud;
  pqmesh::KdTree KdTree;
};

PointIndex::PointIndex(Points points)
  : Impl(std::make_unique<Tree>(std::move(points)))
{
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

Index PointIndex::NumPoints() const
{
  return static_cast<Index>(Impl->Cloud.Data.cols());
}

std::vector<Neighbor> PointIndex::WithinRadius(const Eigen::Vector3d& query, double radius) const
{
  std::vector<Neighbor> found;
  if (NumPoints() == 0 || !(radius >= 0))
  {
    return found;
  }
  std::vector<std::pair<Index, double>> matches;
  nanoflann::SearchParams params;
  params.sorted = false;
  // L2_Simple_Adaptor works with squared distances and keeps those strictly below the bound:
  // search a hair wider, then keep distance <= radius.
  const double squared = radius * radius;
  Impl->KdTree.radiusSearch(query.data(), squared * (1 + 1e-12) + 1e-300, matches, params);
  found.reserve(matches.size());
  for (const auto& match : matches)
  {
    if (match.second <= squared)
    {
      found.push_back({ match.first, std::sqrt(match.second) });
    }
  }
  SortByDistance(found);
  return found;
}

std::vector<Neighbor> PointIndex::Nearest(const Eigen::Vector3d& query, std::size_t k) const
{
  k = std::min<std::size_t>(k, static_cast<std::size_t>(NumPoints()));
  std::vector<Index> ids(k);
  std::vector<double> squared(k);
  const std::size_t n =
    k == 0 ? 0 : Impl->KdTree.knnSearch(query.data(), k, ids.data(), squared.data());
  std::vector<Neighbor> found(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    found[i] = { ids[i], std::sqrt(squared[i]) };
  }
  SortByDistance(found);
  return found;
}

Neighbor PointIndex::Nearest(const Eigen::Vector3d& query) const
{
  const std::vector<Neighbor> found = Nearest(query, 1);
  return found.empty() ? Neighbor{} : found.front();
}

} // namespace pqmesh
