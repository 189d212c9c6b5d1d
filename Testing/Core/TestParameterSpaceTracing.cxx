// Curvature lines traced in the conformal parameter domain (ParameterSpaceTracing.h) against
// exact lines and against the on-mesh tracer (CurvatureLineTracing.h), on irregular meshes:
// accuracy on a surface of revolution (circles and meridians exactly) and on a saddle (lines
// integrated from the exact field), and the distance between the lines of two different
// triangulations of one surface. Figures are recorded as test properties.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "Fields/ConformalParameterization.h"
#include "Lines/CurvatureLineTracing.h"
#include "Lines/ParameterSpaceTracing.h"
#include "Mesh/TriangleGeometry.h"
#include "Quads/QuadExtraction.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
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
HeightSample ParaboloidHeight(double x, double y)
{
  HeightSample s;
  s.Value = 0.5 * (x * x + y * y);
  s.Gradient = { x, y };
  s.Hessian = Eigen::Matrix2d::Identity();
  return s;
}

std::unique_ptr<testing::AnalyticSurface> MakeParaboloid()
{
  return testing::MakeHeightField("paraboloid", ParaboloidHeight, StarDomain{});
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

/// The network of a paraboloid's exact field with a constant spacing, on the mesh or in the
/// conformal plane.
LineTracingResult ParaboloidNetwork(
  const TriangleMesh& mesh, const CurvatureField& truth, Domain domain)
{
  const PrincipalFieldView view{ truth.Normals, truth.Curvatures, truth.Directions1,
    truth.Directions2, truth.Valid };
  LineTracingOptions options;
  options.Domain = domain;
  options.Spacing = 0.12;
  return TraceCurvatureLines(mesh, view, view, {}, options);
}

/// The farthest any line of the network strays from the exact line through its first point
/// (circles: the radius; meridians: the distance from the meridian's plane), in edge lengths.
double ParaboloidNetworkError(const LineTracingResult& network, double edge)
{
  double largest = 0;
  for (const TracedLine& line : network.Lines)
  {
    const Eigen::Vector3d& first = line.Points.front();
    const double radius = std::hypot(first.x(), first.y());
    const Eigen::Vector2d normal = Eigen::Vector2d(-first.y(), first.x()).normalized();
    for (const Eigen::Vector3d& p : line.Points)
    {
      largest = std::max(largest, line.Family == 2 ? std::abs(std::hypot(p.x(), p.y()) - radius)
                                                   : std::abs(normal.dot(p.head<2>())));
    }
  }
  return largest / edge;
}

/// The farthest a line's point, or the middle of its segment, is from the face the line says
/// holds it (each piece of a conformal line must lie in one face for stage 5), in edge lengths.
double LargestOffFace(const TriangleMesh& mesh, const LineTracingResult& network)
{
  double largest = 0;
  const auto off = [&](const Eigen::Vector3d& p, Index f)
  {
    const Face& face = mesh.GetFace(f);
    const Eigen::Vector3d a = mesh.Point(face[0]), b = mesh.Point(face[1]), c = mesh.Point(face[2]);
    const Eigen::Vector3d w = ClosestPointBarycentric(p, a, b, c);
    return (w[0] * a + w[1] * b + w[2] * c - p).norm();
  };
  for (const TracedLine& line : network.Lines)
  {
    const std::size_t n = line.Points.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      largest = std::max(largest, off(line.Points[i], line.Faces[i]));
      if (i + 1 < n || line.Closed) // a closed line's last segment goes back to its first point
      {
        largest =
          std::max(largest, off(0.5 * (line.Points[i] + line.Points[(i + 1) % n]), line.Faces[i]));
      }
    }
  }
  return largest / mesh.MeanEdgeLength();
}

// The whole network (seeding, spacing, stopping) in the conformal plane: every line close to
// its exact circle or meridian on two triangulations, beside the on-mesh network; every piece
// in one face; the quad mesh built in the plane has the surface's topology.
TEST(ConformalNetwork, ParaboloidNetworkFollowsTheExactLines)
{
  const auto paraboloid = MakeParaboloid();
  for (const std::uint64_t meshSeed : { 1u, 2u })
  {
    SCOPED_TRACE("mesh " + std::to_string(meshSeed));
    const GeneratedMesh generated = paraboloid->Mesh(4000, meshSeed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const CurvatureField truth = testing::TruthField(*paraboloid, mesh);
    const LineTracingResult plane = ParaboloidNetwork(mesh, truth, Domain::Conformal);
    const LineTracingResult onMesh = ParaboloidNetwork(mesh, truth, Domain::Surface);
    EXPECT_EQ(plane.Domain, Domain::Conformal);
    EXPECT_TRUE(plane.DomainFallback.empty());
    EXPECT_EQ(plane.Parameters.cols(), mesh.NumVertices());
    EXPECT_EQ(onMesh.Domain, Domain::Surface);
    EXPECT_EQ(onMesh.Parameters.cols(), 0);
    EXPECT_GT(plane.NumSteps, 1000);
    EXPECT_LT(plane.MeanAngleDistortion, 1.02);
    // About as many lines, covering as much.
    for (int f = 0; f < 2; ++f)
    {
      EXPECT_GT(plane.NumLines[f], 5);
      EXPECT_NEAR(plane.NumLines[f], onMesh.NumLines[f], 0.25 * onMesh.NumLines[f] + 2);
      EXPECT_LT(plane.UncoveredFraction[f], 0.02);
    }
    const double h = mesh.MeanEdgeLength();
    const double planeError = ParaboloidNetworkError(plane, h);
    const double meshError = ParaboloidNetworkError(onMesh, h);
    EXPECT_LT(planeError, 0.1);
    EXPECT_LT(LargestOffFace(mesh, plane), 1e-9);
    const std::string key = "Mesh" + std::to_string(meshSeed);
    RecordProperty(key + "PlaneNetworkErrorEdges", std::to_string(planeError));
    RecordProperty(key + "OnMeshNetworkErrorEdges", std::to_string(meshError));

    // Stage 5 on the surface and in the plane, for the same lines.
    const QuadExtractionResult quads = ExtractQuadMeshOnSurface(mesh, plane.Lines);
    const QuadExtractionResult flat = ExtractQuadMeshInPlane(mesh, plane.Parameters, plane.Lines);
    for (const QuadExtractionResult* q : { &quads, &flat })
    {
      EXPECT_TRUE(q->TopologyMatches());
      EXPECT_GT(q->AreaRatio(), 0.99);
      EXPECT_GT(q->Quality.QuadFraction, 0.85);
      EXPECT_GT(q->MinimumCrossingAngle, 60); // circles and meridians cross at 90°
    }
    EXPECT_NEAR(static_cast<double>(flat.Mesh.NumPolygons()),
      static_cast<double>(quads.Mesh.NumPolygons()), 0.05 * quads.Mesh.NumPolygons());
    // Each piece of a line is the image of a straight piece of the plane in one face, so a
    // crossing found in the plane and carried back is the crossing found on the surface.
    std::map<std::array<Index, 2>, std::vector<Eigen::Vector3d>> onSurface;
    for (Index v = 0; v < quads.Mesh.NumPoints(); ++v)
    {
      if (quads.Kinds[static_cast<std::size_t>(v)] == kVertexCrossing)
      {
        onSurface[quads.Lines[static_cast<std::size_t>(v)]].push_back(
          quads.Mesh.Coordinates.col(v));
      }
    }
    int matched = 0;
    for (Index v = 0; v < flat.Mesh.NumPoints(); ++v)
    {
      const auto it = onSurface.find(flat.Lines[static_cast<std::size_t>(v)]);
      if (flat.Kinds[static_cast<std::size_t>(v)] != kVertexCrossing || it == onSurface.end())
      {
        continue;
      }
      double nearest = 1e300;
      for (const Eigen::Vector3d& p : it->second)
      {
        nearest = std::min(nearest, (p - flat.Mesh.Coordinates.col(v)).norm());
      }
      EXPECT_LT(nearest, 1e-9 * h);
      ++matched;
    }
    EXPECT_GT(matched, 100);
    // The circles close (the plane's closing rule), about as many as on the mesh.
    const auto closedCircles = [](const LineTracingResult& r)
    {
      return std::count_if(r.Lines.begin(), r.Lines.end(),
        [](const TracedLine& l) { return l.Family == 2 && l.Closed; });
    };
    EXPECT_GE(closedCircles(plane), 3);
    EXPECT_GE(closedCircles(plane), closedCircles(onMesh) / 2);
    RecordProperty(key + "ClosedCirclesPlane", static_cast<int>(closedCircles(plane)));
    RecordProperty(key + "ClosedCirclesOnMesh", static_cast<int>(closedCircles(onMesh)));
    RecordProperty(key + "QuadsOnSurface", std::to_string(quads.Mesh.NumPolygons()));
    RecordProperty(key + "QuadsInPlane", std::to_string(flat.Mesh.NumPolygons()));
  }
}

// A non-convex domain: the paraboloid over a four-petal flower, whose circles leave and re-enter
// the surface between the petals. Every piece still lies in one face (a step whose chord cuts
// across the boundary ends there), and the network and its quads in the plane hold together.
TEST(ConformalNetwork, FlowerDomainKeepsEveryPieceOnTheSurface)
{
  StarDomain flower;
  flower.Shape = [](double theta) { return 0.7 + 0.3 * std::cos(4 * theta); };
  const auto surface =
    testing::MakeHeightField("paraboloid over a flower", ParaboloidHeight, flower);
  const GeneratedMesh generated = surface->Mesh(5000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*surface, mesh);
  const LineTracingResult plane = ParaboloidNetwork(mesh, truth, Domain::Conformal);
  ASSERT_EQ(plane.Domain, Domain::Conformal) << plane.DomainFallback;
  EXPECT_GT(plane.Lines.size(), 20u);
  EXPECT_LT(LargestOffFace(mesh, plane), 1e-9);
  Index boundaryEnds = 0;
  for (const TracedLine& line : plane.Lines)
  {
    boundaryEnds += (line.StartTermination == kBoundary) + (line.EndTermination == kBoundary);
  }
  EXPECT_GT(boundaryEnds, 20);
  const double error = ParaboloidNetworkError(plane, mesh.MeanEdgeLength());
  EXPECT_LT(error, 0.2);
  RecordProperty("PlaneNetworkErrorEdges", std::to_string(error));
  const QuadExtractionResult flat = ExtractQuadMeshInPlane(mesh, plane.Parameters, plane.Lines);
  EXPECT_TRUE(flat.TopologyMatches());
  EXPECT_GT(flat.AreaRatio(), 0.98);
  // A map that folds a face over its neighbours cannot carry the construction.
  Eigen::Matrix2Xd folded = plane.Parameters;
  const Face& face = mesh.GetFace(mesh.NumFaces() / 2);
  {
    // Corner 0 mirrored across the opposite edge: the face turns over.
    const Eigen::Vector2d b = folded.col(face[1]), e = (folded.col(face[2]) - b).normalized();
    const Eigen::Vector2d a = folded.col(face[0]) - b;
    folded.col(face[0]) = b + 2 * a.dot(e) * e - a;
  }
  EXPECT_THROW(ExtractQuadMeshInPlane(mesh, folded, plane.Lines), PlaneDomainError);
  // Lines of another surface are named as such, not carried into the plane.
  std::vector<TracedLine> moved = plane.Lines;
  moved.front().Points.front().z() += 1;
  EXPECT_THROW(ExtractQuadMeshInPlane(mesh, plane.Parameters, moved), InputError);
}

/// An L-shaped planar mesh of 0.5 squares (the square [1, 2]² cut out), as its own parameters,
/// with a flat field.
struct PlanarL
{
  std::unique_ptr<TriangleMesh> Mesh;
  CurvatureField Field;
  Eigen::Matrix2Xd Uv;
};

PlanarL MakePlanarL()
{
  std::vector<Eigen::Vector3d> points;
  std::vector<Face> faces;
  const auto id = [](int i, int j) { return static_cast<Index>(j * 5 + i); };
  for (int j = 0; j <= 4; ++j)
  {
    for (int i = 0; i <= 4; ++i)
    {
      points.emplace_back(0.5 * i, 0.5 * j, 0); // (2, 2)'s corner vertices stay, unused
    }
  }
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (i >= 2 && j >= 2)
      {
        continue;
      }
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  // Only referenced vertices: drop the notch's interior corners.
  std::vector<Index> used(points.size(), -1);
  Points kept(3, 0);
  std::vector<Eigen::Vector3d> keptPoints;
  for (Face& f : faces)
  {
    for (Index& v : f)
    {
      if (used[static_cast<std::size_t>(v)] < 0)
      {
        used[static_cast<std::size_t>(v)] = static_cast<Index>(keptPoints.size());
        keptPoints.push_back(points[static_cast<std::size_t>(v)]);
      }
      v = used[static_cast<std::size_t>(v)];
    }
  }
  kept.resize(3, static_cast<Index>(keptPoints.size()));
  for (std::size_t k = 0; k < keptPoints.size(); ++k)
  {
    kept.col(static_cast<Index>(k)) = keptPoints[k];
  }
  PlanarL l;
  l.Mesh = std::make_unique<TriangleMesh>(kept, faces);
  const Index n = l.Mesh->NumVertices();
  l.Field.Normals = Points::Zero(3, n);
  l.Field.Normals.row(2).setOnes();
  l.Field.Curvatures = Eigen::Matrix2Xd::Zero(2, n);
  l.Field.Curvatures.row(0).setOnes(); // an anisotropic constant field: lines along x and y
  l.Field.Directions1 = Points::Zero(3, n);
  l.Field.Directions1.row(0).setOnes();
  l.Field.Directions2 = Points::Zero(3, n);
  l.Field.Directions2.row(1).setOnes();
  l.Field.Valid.assign(static_cast<std::size_t>(n), 1);
  l.Uv = kept.topRows(2);
  return l;
}

// Crossings: through an interior vertex each piece lies in its face; across the notch the walk
// stops on the boundary edge it leaves by.
TEST(ConformalNetwork, CrossingsCutSegmentsAtEdgesAndTheBoundary)
{
  const PlanarL l = MakePlanarL();
  const PrincipalFieldView view{ l.Field.Normals, l.Field.Curvatures, l.Field.Directions1,
    l.Field.Directions2, l.Field.Valid };
  const ConformalPlaneField plane(*l.Mesh, l.Uv, view, {});
  const auto inFace = [&](const Eigen::Vector2d& q, Index f)
  { return plane.Barycentric(f, q).minCoeff() >= -1e-9; };
  const auto check = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  {
    const PlaneLocation from = plane.Locate(a, 0);
    EXPECT_NE(from.Face, kInvalidIndex);
    const PlaneCrossings c = plane.Crossings(from, b);
    Eigen::Vector2d previous = a;
    Index face = from.Face;
    for (const PlaneLocation& piece : c.Pieces)
    {
      const Eigen::Vector2d end = plane.ToPlane(piece);
      EXPECT_TRUE(inFace(0.5 * (previous + end), face)) << end.transpose();
      EXPECT_TRUE(inFace(end, piece.Face));
      // On the segment.
      const Eigen::Vector2d d = (b - a).normalized();
      EXPECT_NEAR(d.x() * (end - a).y() - d.y() * (end - a).x(), 0, 1e-12);
      previous = end;
      face = piece.Face;
    }
    return c;
  };
  // Through the interior vertex (0.5, 0.5), across the diagonals.
  const PlaneCrossings through = check({ 0.25, 0.75 }, { 0.75, 0.25 });
  EXPECT_EQ(through.End, PlaneCrossings::Reached);
  EXPECT_TRUE(plane.ToPlane(through.Pieces.back()).isApprox(Eigen::Vector2d(0.75, 0.25)));
  // From one arm to the other across the cut-out square: out at x = 1 or y = 1 beyond (1, 1).
  const PlaneCrossings across = check({ 1.8, 0.9 }, { 0.9, 1.8 });
  EXPECT_EQ(across.End, PlaneCrossings::Boundary);
  const Eigen::Vector2d out = plane.ToPlane(across.Pieces.back());
  EXPECT_NEAR(out.y(), 1.0, 1e-12);
  EXPECT_NEAR(out.x(), 1.7, 1e-12);
  // Inside one face: the end itself.
  const PlaneCrossings inside = check({ 0.1, 0.05 }, { 0.2, 0.06 });
  EXPECT_EQ(inside.End, PlaneCrossings::Reached);
  EXPECT_EQ(inside.Pieces.size(), 1u);
  // A zero heading cannot start a walk (both halves would go the same way).
  PlaneWalk walk;
  EXPECT_EQ(plane.Start(plane.Locate({ 0.3, 0.3 }, 0), 1, Eigen::Vector2d::Zero(), walk),
    PlaneStepStatus::Invalid);
  EXPECT_EQ(plane.Start(plane.Locate({ 0.3, 0.3 }, 0), 1, Eigen::Vector2d(0, -1), walk),
    PlaneStepStatus::Accepted);
  EXPECT_NEAR(std::abs(walk.Direction.x()), 1, 1e-9); // family 1: along x
}

// The map's solve (CHOLMOD, BLAS) and the coverage run on threads; the lines are traced in
// order: one thread or all give the same map and the same lines.
TEST(ConformalNetwork, ResultDoesNotDependOnThreads)
{
  const auto paraboloid = MakeParaboloid();
  const GeneratedMesh generated = paraboloid->Mesh(2000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*paraboloid, mesh);
  SetThreadCount(1);
  const LineTracingResult one = ParaboloidNetwork(mesh, truth, Domain::Conformal);
  SetThreadCount(0);
  const LineTracingResult all = ParaboloidNetwork(mesh, truth, Domain::Conformal);
  ASSERT_EQ(one.Lines.size(), all.Lines.size());
  for (std::size_t i = 0; i < one.Lines.size(); ++i)
  {
    ASSERT_EQ(one.Lines[i].Points, all.Lines[i].Points);
  }
  EXPECT_EQ(one.Parameters, all.Parameters);
}

// Not a disc: traced on the mesh, and the result says why.
TEST(ConformalNetwork, ClosedSurfaceFallsBackToTheMesh)
{
  const auto ellipsoid = testing::MakeEllipsoid(1.0, 0.8, 0.6);
  const GeneratedMesh generated = ellipsoid->Mesh(2000, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*ellipsoid, mesh);
  const LineTracingResult result = ParaboloidNetwork(mesh, truth, Domain::Conformal);
  EXPECT_EQ(result.Domain, Domain::Surface);
  EXPECT_NE(result.DomainFallback.find("closed"), std::string::npos) << result.DomainFallback;
  EXPECT_GT(result.Lines.size(), 4u);
  EXPECT_EQ(result.Parameters.cols(), 0);
  EXPECT_EQ(result.NumSteps, 0);
  // The extraction in a plane needs one: wrong sizes are an input error.
  EXPECT_THROW(ExtractQuadMeshInPlane(mesh, Eigen::Matrix2Xd(2, 3), result.Lines), InputError);
  LineTracingOptions bad;
  bad.DomainTolerance = 0;
  const PrincipalFieldView view{ truth.Normals, truth.Curvatures, truth.Directions1,
    truth.Directions2, truth.Valid };
  EXPECT_THROW(TraceCurvatureLines(mesh, view, view, {}, bad), InputError);
}

} // namespace
} // namespace pqmesh
