// Curvature lines traced in the conformal parameter domain (ParameterSpaceTracing.h) against
// exact lines and against the on-mesh tracer (CurvatureLineTracing.h), on irregular meshes:
// accuracy on a surface of revolution (circles and meridians exactly) and on a saddle (lines
// integrated from the exact field), and the distance between the lines of two different
// triangulations of one surface. Figures are recorded as test properties.
#include "AnalyticSurfaces.h"
#include "ConformalParameterization.h"
#include "CurvatureErrors.h"
#include "CurvatureEstimation.h"
#include "CurvatureLineTracing.h"
#include "Error.h"
#include "Parallel.h"
#include "ParameterSpaceTracing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace pqmesh
{
namespace
{

using Polyline = std::vector<Eigen::Vector3d>;

/// The largest distance from a point of `a` to the polyline `b`.
double LargestDistance(const Polyline& a, const Polyline& b)
{
  double largest = 0;
  for (const Eigen::Vector3d& p : a)
  {
    double nearest = 1e300;
    for (std::size_t i = 0; i + 1 < b.size(); ++i)
    {
      const Eigen::Vector3d d = b[i + 1] - b[i];
      const double t = std::clamp((p - b[i]).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      nearest = std::min(nearest, (b[i] + t * d - p).norm());
    }
    largest = std::max(largest, nearest);
  }
  return largest;
}

/// How far apart two lines of one seed are where both go: the largest distance from a point of
/// the shorter to the longer (where a line stops is a threshold's decision, and the two
/// triangulations' lines may stop a step apart).
double Apart(const Polyline& a, const Polyline& b)
{
  return a.size() <= b.size() ? LargestDistance(a, b) : LargestDistance(b, a);
}

/// The paraboloid z = (x² + y²) / 2 over the unit disc: its curvature lines are the meridians
/// and the circles. With the normals up, k = −1 / (1 + r²)^{3/2} along the meridians is the
/// larger (family 1), −1 / sqrt(1 + r²) along the circles family 2.
std::unique_ptr<testing::AnalyticSurface> MakeParaboloid()
{
  return testing::MakeHeightField(
    "paraboloid",
    [](double x, double y)
    {
      HeightSample s;
      s.Value = 0.5 * (x * x + y * y);
      s.Gradient = { x, y };
      s.Hessian = Eigen::Matrix2d::Identity();
      return s;
    },
    StarDomain{});
}

/// A line of the exact field of a height field through (x, y), integrated in the plane with
/// small RK4 steps (1e-3), both ways, while `inside` (which should reach beyond the mesh, so
/// that the exact line covers the traced one). The height comes from the implicit form,
/// F = z − f(x, y), whose level sets are the surface shifted: TruthAt needs no point on it.
Polyline ExactLine(const testing::AnalyticSurface& surface, Eigen::Vector2d start, int family,
  const std::function<bool(const Eigen::Vector2d&)>& inside, int steps = 20000)
{
  const auto lift = [&](const Eigen::Vector2d& q)
  {
    double value = 0;
    Eigen::Vector3d gradient;
    Eigen::Matrix3d hessian;
    surface.Implicit(Eigen::Vector3d(q.x(), q.y(), 0), value, gradient, hessian);
    return Eigen::Vector3d(q.x(), q.y(), -value);
  };
  const auto direction = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& heading)
  {
    const testing::SurfaceTruth t = surface.TruthAt(lift(q));
    const Eigen::Vector3d e = family == 1 ? t.E1 : t.E2;
    Eigen::Vector2d d(e.x(), e.y());
    d.normalize();
    return d.dot(heading) < 0 ? Eigen::Vector2d(-d) : d;
  };
  Polyline halves[2];
  const Eigen::Vector2d first = direction(start, Eigen::Vector2d::UnitX());
  for (int side = 0; side < 2; ++side)
  {
    Eigen::Vector2d q = start;
    Eigen::Vector2d heading = side == 0 ? first : Eigen::Vector2d(-first);
    const double h = 1e-3;
    for (int step = 0; step < steps && inside(q); ++step)
    {
      const Eigen::Vector2d k1 = direction(q, heading);
      const Eigen::Vector2d k2 = direction(q + 0.5 * h * k1, k1);
      const Eigen::Vector2d k3 = direction(q + 0.5 * h * k2, k1);
      const Eigen::Vector2d k4 = direction(q + h * k3, k1);
      q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      heading = k4;
      halves[side].push_back(lift(q));
    }
  }
  Polyline line(halves[1].rbegin(), halves[1].rend());
  line.push_back(lift(start));
  line.insert(line.end(), halves[0].begin(), halves[0].end());
  return line;
}

/// The on-mesh tracer's line of `family` through `seed` alone.
Polyline OnMeshLine(const TriangleMesh& mesh, const CurvatureField& field,
  const Eigen::Vector3d& seed, int family, double maximumLength)
{
  const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
    field.Directions2, field.Valid };
  LineTracingOptions options;
  options.Families = family;
  options.MaximumLines = 1;
  options.FillFactor = 0;
  options.MaximumLength = maximumLength;
  const LineTracingResult result =
    TraceCurvatureLines(mesh, view, view, {}, options, { UserSeed{ seed, family } });
  EXPECT_EQ(result.Lines.size(), 1u);
  if (result.Lines.empty())
  {
    return {};
  }
  Polyline line = result.Lines.front().Points;
  if (result.Lines.front().Closed)
  {
    line.push_back(line.front());
  }
  return line;
}

struct Traced
{
  Polyline Plane;
  Polyline OnMesh;
  double EdgeLength = 0;
};

/// Both tracers' lines of `family` through `seed` on a mesh of `surface`, with the exact tensors
/// at the vertices or (`estimated`) the jet fit's.
Traced TraceBoth(const testing::AnalyticSurface& surface, int vertices, std::uint64_t meshSeed,
  const Eigen::Vector3d& seed, int family, bool estimated = false, double maximumLength = 0)
{
  const GeneratedMesh generated = surface.Mesh(vertices, meshSeed);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth =
    estimated ? EstimateCurvature(mesh) : testing::TruthField(surface, mesh);
  const ConformalParameterizationResult map = ComputeConformalParameterization(mesh);
  const PrincipalFieldView view{ truth.Normals, truth.Curvatures, truth.Directions1,
    truth.Directions2, truth.Valid };
  ParameterSpaceTracingOptions options;
  options.MaximumLength = maximumLength;
  const std::vector<ParameterSpaceLine> lines =
    TraceInParameterSpace(mesh, map.Coordinates, view, { UserSeed{ seed, family } }, options);
  Traced traced;
  traced.EdgeLength = mesh.MeanEdgeLength();
  EXPECT_EQ(lines.size(), 1u);
  if (!lines.empty())
  {
    traced.Plane = lines.front().Points;
    if (lines.front().Closed)
    {
      traced.Plane.push_back(traced.Plane.front());
    }
    EXPECT_GT(lines.front().NumSteps, 3);
  }
  traced.OnMesh = OnMeshLine(mesh, truth, seed, family, maximumLength);
  return traced;
}

/// Both tracers' lines on two triangulations against the exact line, in mean edge lengths.
struct Comparison
{
  double PlaneError = 0; ///< the farthest point of either plane line from the exact line
  double OnMeshError = 0;
  double PlaneApart = 0; ///< Apart of the two triangulations' plane lines
  double OnMeshApart = 0;
};

Comparison Compare(const Traced& a, const Traced& b, const Polyline& exact)
{
  const double h = a.EdgeLength;
  Comparison c;
  c.PlaneError = std::max(LargestDistance(a.Plane, exact), LargestDistance(b.Plane, exact)) / h;
  c.OnMeshError = std::max(LargestDistance(a.OnMesh, exact), LargestDistance(b.OnMesh, exact)) / h;
  c.PlaneApart = Apart(a.Plane, b.Plane) / h;
  c.OnMeshApart = Apart(a.OnMesh, b.OnMesh) / h;
  return c;
}

/// Records a comparison's figures as test properties named `key` + what.
void Record(const std::string& key, const Comparison& c)
{
  ::testing::Test::RecordProperty(key + "PlaneErrorEdges", std::to_string(c.PlaneError));
  ::testing::Test::RecordProperty(key + "OnMeshErrorEdges", std::to_string(c.OnMeshError));
  ::testing::Test::RecordProperty(key + "PlaneApartEdges", std::to_string(c.PlaneApart));
  ::testing::Test::RecordProperty(key + "OnMeshApartEdges", std::to_string(c.OnMeshApart));
}

// Circles and meridians of a paraboloid: the deviation from the exact line, in edge lengths,
// for both tracers on two triangulations, and the distance between the two triangulations'
// lines.
TEST(ParameterSpaceTracing, ParaboloidCirclesAndMeridians)
{
  const auto paraboloid = MakeParaboloid();
  for (const double r : { 0.45, 0.75 })
  {
    for (const int family : { 1, 2 })
    {
      SCOPED_TRACE("r " + std::to_string(r) + ", family " + std::to_string(family));
      const Eigen::Vector3d seed(r, 0.1, 0.5 * (r * r + 0.01));
      const double radius = std::hypot(r, 0.1);
      const double angle = std::atan2(0.1, r);
      const auto deviation = [&](const Polyline& line)
      {
        double largest = 0;
        for (const Eigen::Vector3d& p : line)
        {
          const double rho = std::hypot(p.x(), p.y());
          largest = std::max(
            largest, family == 2 ? std::abs(rho - radius)
                                 : rho * std::abs(std::sin(std::atan2(p.y(), p.x()) - angle)));
        }
        return largest;
      };
      const Traced a = TraceBoth(*paraboloid, 4000, 1, seed, family);
      const Traced b = TraceBoth(*paraboloid, 4000, 2, seed, family);
      ASSERT_GT(a.Plane.size(), 10u);
      ASSERT_GT(b.Plane.size(), 10u);
      const double h = a.EdgeLength;
      const double planeError = std::max(deviation(a.Plane), deviation(b.Plane)) / h;
      const double meshError = std::max(deviation(a.OnMesh), deviation(b.OnMesh)) / h;
      const double planeApart = Apart(a.Plane, b.Plane) / h;
      const double meshApart = Apart(a.OnMesh, b.OnMesh) / h;
      EXPECT_LT(planeError, 0.02); // measured 0.002–0.005
      EXPECT_LT(planeApart, 0.05); // measured 0.004–0.015
      const std::string key = (family == 2 ? "Circle" : "Meridian") + std::to_string(int(r * 100));
      RecordProperty(key + "PlaneErrorEdges", std::to_string(planeError));
      RecordProperty(key + "OnMeshErrorEdges", std::to_string(meshError));
      RecordProperty(key + "PlaneApartEdges", std::to_string(planeApart));
      RecordProperty(key + "OnMeshApartEdges", std::to_string(meshApart));
    }
  }
}

// A saddle z = (x² − y²) / 2 over the unit disc: lines against the exact field's, integrated
// finely.
TEST(ParameterSpaceTracing, SaddleAgainstTheExactLines)
{
  const HeightFunction height = [](double x, double y)
  {
    HeightSample s;
    s.Value = 0.5 * (x * x - y * y);
    s.Gradient = { x, -y };
    s.Hessian << 1, 0, 0, -1;
    return s;
  };
  const auto saddle = testing::MakeHeightField("saddle", height, StarDomain{});
  for (const int family : { 1, 2 })
  {
    SCOPED_TRACE("family " + std::to_string(family));
    const Eigen::Vector2d start(0.3, 0.2);
    const Eigen::Vector3d seed(start.x(), start.y(), height(start.x(), start.y()).Value);
    const Polyline exact =
      ExactLine(*saddle, start, family, [](const Eigen::Vector2d& q) { return q.norm() < 1.05; });
    const Traced a = TraceBoth(*saddle, 4000, 1, seed, family);
    const Traced b = TraceBoth(*saddle, 4000, 2, seed, family);
    const Comparison c = Compare(a, b, exact);
    EXPECT_LT(c.PlaneError, 0.02); // measured 0.005–0.007
    EXPECT_LT(c.PlaneApart, 0.05); // measured 0.007–0.009
    Record(family == 1 ? "Family1" : "Family2", c);
  }
}

// Two Gaussian bumps (not a quadric, so the jet fit is not exact), with the jet fit's tensors,
// which differ between the two triangulations: both tracers against the exact lines, and the
// lines of the two triangulations against each other.
TEST(ParameterSpaceTracing, BumpsWithEstimatedCurvature)
{
  const auto bumps = testing::MakeTwoBumps();
  const auto inside = [](const Eigen::Vector2d& q)
  { return std::hypot(q.x() / 1.5, q.y() / 1.2) < 1.05; };
  for (const Eigen::Vector2d& start : { Eigen::Vector2d(0.1, -0.1), Eigen::Vector2d(-0.9, -0.5) })
  {
    for (const int family : { 1, 2 })
    {
      SCOPED_TRACE("family " + std::to_string(family) + " from " + std::to_string(start.x()));
      // Lines of 2 length units each way at most (some wind around a bump's top, an umbilic,
      // where a small drift moves a line between the exact line's turns); the exact line goes
      // on for 3.
      const Polyline exact = ExactLine(*bumps, start, family, inside, 3000);
      const Eigen::Vector3d seed = exact[exact.size() / 2];
      const Traced a = TraceBoth(*bumps, 6000, 1, seed, family, true, 2);
      const Traced b = TraceBoth(*bumps, 6000, 2, seed, family, true, 2);
      ASSERT_GT(a.Plane.size(), 10u);
      ASSERT_GT(b.Plane.size(), 10u);
      const Comparison c = Compare(a, b, exact);
      EXPECT_LT(c.PlaneError, 1.0); // measured 0.01–0.48 (on the mesh: 0.03–0.38)
      EXPECT_LT(c.PlaneApart, 0.1); // measured 0.005–0.033 (on the mesh: 0.011–0.23)
      const std::string key =
        "Family" + std::to_string(family) + (start.x() > 0 ? "Centre" : "Side");
      Record(key, c);
      RecordProperty(key + "PlaneLength", std::to_string(a.Plane.size()));
    }
  }
}

// Lines are traced in parallel, each on its own: one thread or all give the same points.
TEST(ParameterSpaceTracing, ResultDoesNotDependOnThreads)
{
  const auto paraboloid = MakeParaboloid();
  const GeneratedMesh generated = paraboloid->Mesh(2000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*paraboloid, mesh);
  const PrincipalFieldView view{ truth.Normals, truth.Curvatures, truth.Directions1,
    truth.Directions2, truth.Valid };
  const Eigen::Matrix2Xd uv = ComputeConformalParameterization(mesh).Coordinates;
  std::vector<UserSeed> seeds;
  for (int i = 0; i < 12; ++i)
  {
    const double a = 0.5 * i;
    seeds.push_back({ Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a), 0.18), 0 });
  }
  SetThreadCount(1);
  const auto one = TraceInParameterSpace(mesh, uv, view, seeds);
  SetThreadCount(0);
  const auto all = TraceInParameterSpace(mesh, uv, view, seeds);
  ASSERT_EQ(one.size(), all.size());
  for (std::size_t i = 0; i < one.size(); ++i)
  {
    ASSERT_EQ(one[i].Points.size(), all[i].Points.size());
    for (std::size_t k = 0; k < one[i].Points.size(); ++k)
    {
      EXPECT_EQ(one[i].Points[k], all[i].Points[k]);
    }
  }
}

TEST(ParameterSpaceTracing, BadInputIsAnError)
{
  const GeneratedMesh generated = MakeParaboloid()->Mesh(500, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*MakeParaboloid(), mesh);
  const PrincipalFieldView view{ truth.Normals, truth.Curvatures, truth.Directions1,
    truth.Directions2, truth.Valid };
  const Eigen::Matrix2Xd uv = ComputeConformalParameterization(mesh).Coordinates;
  EXPECT_THROW(TraceInParameterSpace(mesh, Eigen::Matrix2Xd(2, 3), view, {}), InputError);
  EXPECT_THROW(
    TraceInParameterSpace(mesh, uv, view, { UserSeed{ Eigen::Vector3d::Zero(), 3 } }), InputError);
  ParameterSpaceTracingOptions bad;
  bad.Tolerance = 0;
  EXPECT_THROW(TraceInParameterSpace(mesh, uv, view, {}, bad), InputError);
  // A seed far off the surface is located on it; both families of a seed of family 0.
  const auto lines = TraceInParameterSpace(mesh, uv, view, { UserSeed{ { 0.5, 0, 5 }, 0 } });
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].Family, 1);
  EXPECT_EQ(lines[1].Family, 2);
}

} // namespace
} // namespace pqmesh
