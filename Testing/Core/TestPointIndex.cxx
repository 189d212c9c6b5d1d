// The k-d tree against brute force; even samples (they use it).
#include "Mesh/EvenSamples.h"
#include "Mesh/GrowingPointIndex.h"
#include "Mesh/PointIndex.h"
#include "Random.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace pqmesh
{
namespace
{

Points RandomPoints(int n, std::uint64_t seed)
{
  Random random(seed);
  Points points(3, n);
  for (int i = 0; i < n; ++i)
  {
    points.col(i) =
      Eigen::Vector3d(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-0.2, 0.2));
  }
  return points;
}

std::vector<Neighbor> BruteForce(const Points& points, const Eigen::Vector3d& q)
{
  std::vector<Neighbor> all;
  for (Index i = 0; i < points.cols(); ++i)
  {
    all.push_back({ i, (points.col(i) - q).norm() });
  }
  std::sort(all.begin(), all.end(),
    [](const Neighbor& a, const Neighbor& b)
    { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Id < b.Id); });
  return all;
}

TEST(PointIndex, RadiusAndNearestMatchBruteForce)
{
  const Points points = RandomPoints(3000, 5);
  const PointIndex index(points);
  EXPECT_EQ(index.NumPoints(), 3000);
  Random random(6);
  for (int query = 0; query < 60; ++query)
  {
    const Eigen::Vector3d q(
      random.Uniform(-1.2, 1.2), random.Uniform(-1.2, 1.2), random.Uniform(-0.3, 0.3));
    const std::vector<Neighbor> all = BruteForce(points, q);
    const double radius = random.Uniform(0.0, 0.3);
    const std::vector<Neighbor> found = index.WithinRadius(q, radius);
    std::vector<Neighbor> expected;
    for (const Neighbor& n : all)
    {
      if (n.Distance <= radius)
      {
        expected.push_back(n);
      }
    }
    ASSERT_EQ(found.size(), expected.size());
    for (std::size_t i = 0; i < found.size(); ++i)
    {
      EXPECT_EQ(found[i].Id, expected[i].Id);
      EXPECT_NEAR(found[i].Distance, expected[i].Distance, 1e-12);
    }
    const std::vector<Neighbor> nearest = index.Nearest(q, 7);
    ASSERT_EQ(nearest.size(), 7u);
    for (std::size_t i = 0; i < nearest.size(); ++i)
    {
      EXPECT_NEAR(nearest[i].Distance, all[i].Distance, 1e-12);
    }
    EXPECT_EQ(index.Nearest(q).Id, all[0].Id);
  }
}

TEST(PointIndex, TiesAreOrderedByIndex)
{
  Points points(3, 4);
  points.col(0) = Eigen::Vector3d(1, 0, 0);
  points.col(1) = Eigen::Vector3d(0, 0, 0);
  points.col(2) = Eigen::Vector3d(1, 0, 0);
  points.col(3) = Eigen::Vector3d(-1, 0, 0);
  const PointIndex index(points);
  const std::vector<Neighbor> found = index.WithinRadius(Eigen::Vector3d::Zero(), 1.0);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].Id, 1);
  EXPECT_EQ(found[1].Id, 0);
  EXPECT_EQ(found[2].Id, 2);
  EXPECT_EQ(found[3].Id, 3);
  EXPECT_EQ(index.WithinRadius(Eigen::Vector3d(1, 0, 0), 0.0).size(), 2u);
}

TEST(PointIndex, EmptyAndSmall)
{
  const PointIndex empty{ Points(3, 0) };
  EXPECT_TRUE(empty.WithinRadius(Eigen::Vector3d::Zero(), 10).empty());
  EXPECT_TRUE(empty.Nearest(Eigen::Vector3d::Zero(), 3).empty());
  EXPECT_EQ(empty.Nearest(Eigen::Vector3d::Zero()).Id, kInvalidIndex);
  const PointIndex two{ RandomPoints(2, 1) };
  EXPECT_EQ(two.Nearest(Eigen::Vector3d::Zero(), 5).size(), 2u);
  EXPECT_TRUE(two.WithinRadius(Eigen::Vector3d::Zero(), -1).empty());
}

// The growing index against brute force while points are added and removed.
TEST(GrowingPointIndex, AgreesWithBruteForceWhileItGrowsAndShrinks)
{
  const Points points = RandomPoints(3000, 5);
  GrowingPointIndex index;
  EXPECT_EQ(index.Nearest(Eigen::Vector3d::Zero()).Id, kInvalidIndex);
  EXPECT_FALSE(index.AnyWithin(Eigen::Vector3d::Zero(), 10));
  std::vector<char> present;
  Random random(9);
  for (Index i = 0; i < points.cols(); ++i)
  {
    EXPECT_EQ(index.Add(points.col(i)), i);
    present.push_back(1);
    if (i % 7 == 3)
    {
      const Index gone = static_cast<Index>(random.Uniform(0, static_cast<double>(i)));
      index.Remove(gone);
      present[static_cast<std::size_t>(gone)] = 0;
    }
    if (i % 250 != 0)
    {
      continue;
    }
    const Eigen::Vector3d q(random.Uniform(-1, 1), random.Uniform(-1, 1), 0);
    std::vector<Neighbor> expected;
    for (Index j = 0; j <= i; ++j)
    {
      const double d = (points.col(j) - q).norm();
      if (present[static_cast<std::size_t>(j)] && d <= 0.2)
      {
        expected.push_back({ j, d });
      }
    }
    std::sort(expected.begin(), expected.end(),
      [](const Neighbor& a, const Neighbor& b) { return a.Distance < b.Distance; });
    const std::vector<Neighbor> found = index.WithinRadius(q, 0.2);
    ASSERT_EQ(found.size(), expected.size());
    for (std::size_t k = 0; k < found.size(); ++k)
    {
      EXPECT_EQ(found[k].Id, expected[k].Id);
    }
    EXPECT_EQ(index.AnyWithin(q, 0.2), !expected.empty());
    if (!expected.empty())
    {
      EXPECT_EQ(index.Nearest(q).Id, expected.front().Id);
      // An acceptance test sees the candidates; rejecting all of them finds nothing.
      int seen = 0;
      EXPECT_FALSE(index.AnyWithin(q, 0.2, [&](Index, double) { return ++seen < 0; }));
      EXPECT_EQ(seen, static_cast<int>(expected.size()));
      EXPECT_TRUE(
        index.AnyWithin(q, 0.2, [&](Index id, double) { return id == expected.back().Id; }));
    }
  }
}

// A maximal Poisson-disc subset: no two samples closer than the spacing, every point within
// the spacing of a sample, non-finite points never chosen, the same answer every time.
TEST(EvenSamples, AreFarApartAndCoverEveryPoint)
{
  Points points = RandomPoints(4000, 11);
  points.col(17).setConstant(std::numeric_limits<double>::quiet_NaN());
  const double spacing = 0.1;
  const std::vector<Index> samples = SampleEvenly(points, spacing);
  ASSERT_GT(samples.size(), 50u);
  EXPECT_TRUE(std::is_sorted(samples.begin(), samples.end()));
  EXPECT_EQ(std::find(samples.begin(), samples.end(), 17), samples.end());
  for (std::size_t a = 0; a < samples.size(); ++a)
  {
    for (std::size_t b = a + 1; b < samples.size(); ++b)
    {
      ASSERT_GE((points.col(samples[a]) - points.col(samples[b])).norm(), spacing);
    }
  }
  for (Index i = 0; i < points.cols(); ++i)
  {
    if (i == 17)
    {
      continue;
    }
    double nearest = 1e9;
    for (const Index s : samples)
    {
      nearest = std::min(nearest, (points.col(i) - points.col(s)).norm());
    }
    ASSERT_LT(nearest, spacing) << "point " << i;
  }
  EXPECT_EQ(SampleEvenly(points, spacing), samples);
  EXPECT_TRUE(SampleEvenly(Points(3, 0), spacing).empty());
  EXPECT_THROW(SampleEvenly(points, 0.0), InputError);
  EXPECT_THROW(SampleEvenly(points, std::numeric_limits<double>::infinity()), InputError);
}

} // namespace
} // namespace pqmesh
