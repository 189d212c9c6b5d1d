// Stage 4: networks of curvature lines on irregular meshes of analytic surfaces (exact and
// estimated tensor fields): lines follow the known curvature lines, lie on the mesh, never
// cross within a family, are evenly spaced and cover the surface.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "LineReport.h"
#include "Lines/CurvatureLineTracing.h"
#include "Relative/RelativeCurvature.h"
#include "Relative/RelativeSphere.h"
#include "Support/Error.h"
#include "Support/Parallel.h"
#include "Umbilics/UmbilicDetection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pqmesh
{
namespace
{

using namespace testing;

constexpr double kPi = 3.14159265358979323846;

double Wrapped(double angle)
{
  return std::remainder(angle, 2 * kPi);
}

// Torus around z with major radius R and tube radius r: family 1 (k = 1/r) runs around the
// tube (meridians, φ constant), family 2 along the axis' circles (parallels, v constant). The
// deviation of a line from the circle through its first point, measured along the surface (the
// angle off the circle times the radius it turns on), so the mesh's chordal sag does not count.
double LargestCircleDeviation(const TracedLine& line, double R)
{
  const auto angles = [R](const Eigen::Vector3d& p)
  {
    const double rho = std::hypot(p.x(), p.y());
    return std::array<double, 3>{ std::atan2(p.y(), p.x()), std::atan2(p.z(), rho - R), rho };
  };
  const auto first = angles(line.Points.front());
  double largest = 0;
  for (const Eigen::Vector3d& p : line.Points)
  {
    const auto a = angles(p);
    const double off =
      line.Family == 1 ? std::abs(Wrapped(a[0] - first[0])) * a[2]
                       : std::abs(Wrapped(a[1] - first[1])) *
                           (p - Eigen::Vector3d(R * std::cos(a[0]), R * std::sin(a[0]), 0)).norm();
    largest = std::max(largest, off);
  }
  return largest;
}

TEST(CurvatureLines, TorusLinesAreMeridiansAndParallels)
{
  const double R = 4, r = 1;
  const auto surface = MakeTorus(R, r);
  const GeneratedMesh generated = surface->Mesh(30000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (const bool exact : { true, false })
  {
    for (const LineIntegration integration :
      { LineIntegration::RungeKutta, LineIntegration::FaceSegments })
    {
      LineTracingOptions options;
      options.Integration = integration;
      const LineTracingResult result =
        Trace(mesh, exact ? TruthField(*surface, mesh) : EstimateCurvature(mesh), options);
      const bool reference = integration == LineIntegration::FaceSegments;
      SCOPED_TRACE(std::string(exact ? "exact" : "jet") + (reference ? " segments: " : " rk4: ") +
                   Describe(result));
      double worst[2] = { 0, 0 };
      int closed[2] = { 0, 0 };
      for (const TracedLine& line : result.Lines)
      {
        worst[line.Family - 1] = std::max(worst[line.Family - 1], LargestCircleDeviation(line, R));
        closed[line.Family - 1] += line.Closed;
      }
      std::cout << (exact ? "exact" : "jet") << (reference ? " segments" : " rk4")
                << ": deviation meridians " << worst[0] / r << " r, parallels " << worst[1] / r
                << " r; closed " << closed[0] << " / " << result.NumLines[0] << ", " << closed[1]
                << " / " << result.NumLines[1] << "\n  " << Describe(result) << "\n";
      if (!reference)
      {
        EXPECT_LT(std::max(worst[0], worst[1]), (exact ? 1e-3 : 2e-2) * r);
      }
      EXPECT_EQ(CountSameFamilyCrossings(mesh, result), 0);
      EXPECT_LT(LargestDistanceFromFaces(mesh, result), 1e-6 * mesh.MeanEdgeLength());
    }
  }
}

// The angle (degrees) between each segment and the exact principal direction of its family at
// the segment's midpoint; the median over all segments.
double MedianAngleToTruth(const LineTracingResult& result, const AnalyticSurface& surface)
{
  std::vector<double> angles;
  for (const TracedLine& line : result.Lines)
  {
    for (std::size_t i = 0; i + 1 < line.Points.size(); ++i)
    {
      const Eigen::Vector3d t = line.Points[i + 1] - line.Points[i];
      if (!(t.norm() > 0))
      {
        continue;
      }
      const SurfaceTruth truth = surface.TruthAt(0.5 * (line.Points[i] + line.Points[i + 1]));
      const Eigen::Vector3d e = line.Family == 1 ? truth.E1 : truth.E2;
      angles.push_back(std::acos(std::min(1.0, std::abs(t.normalized().dot(e)))) * 180 / kPi);
    }
  }
  if (angles.empty())
  {
    return 180;
  }
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return angles[angles.size() / 2];
}

// A 4× finer mesh of the torus (estimated field): the lines come closer to the circles.
TEST(CurvatureLines, RefinementBringsTheLinesCloserToTheCircles)
{
  const double R = 4, r = 1;
  const auto surface = MakeTorus(R, r);
  double previous = 0;
  for (const int vertices : { 7500, 30000 })
  {
    const GeneratedMesh generated = surface->Mesh(vertices, 5);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const LineTracingResult result = Trace(mesh, EstimateCurvature(mesh));
    double worst = 0;
    for (const TracedLine& line : result.Lines)
    {
      worst = std::max(worst, LargestCircleDeviation(line, R));
    }
    std::cout << vertices << " vertices: deviation " << worst / r << " r\n";
    if (previous > 0)
    {
      EXPECT_LT(worst, 0.5 * previous);
    }
    previous = worst;
  }
}

// Open cylinder: circles (k = ±1/r) closed, rulings (k = 0) straight from boundary to
// boundary. Which family is which depends on the side the normals are on.
TEST(CurvatureLines, CylinderRulingsAndCircles)
{
  const double r = 1;
  const auto surface = MakeCylinder(r, 4);
  const GeneratedMesh generated = surface->Mesh(20000, 7);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const int circles = std::abs(surface->TruthAt(Eigen::Vector3d(r, 0, 0)).E1.z()) < 0.5 ? 1 : 2;
  for (const bool exact : { true, false })
  {
    const LineTracingResult result =
      Trace(mesh, exact ? TruthField(*surface, mesh) : EstimateCurvature(mesh));
    SCOPED_TRACE(std::string(exact ? "exact: " : "jet: ") + Describe(result));
    ASSERT_GT(result.NumLines[0], 5);
    ASSERT_GT(result.NumLines[1], 5);
    double worst = 0;
    for (const TracedLine& line : result.Lines)
    {
      const Eigen::Vector3d& a = line.Points.front();
      for (const Eigen::Vector3d& p : line.Points)
      {
        worst = std::max(
          worst, line.Family == circles
                   ? std::abs(p.z() - a.z())
                   : r * std::abs(Wrapped(std::atan2(p.y(), p.x()) - std::atan2(a.y(), a.x()))));
      }
      // Circles away from the boundary close (near it the estimate is one-sided).
      if (line.Family == circles && std::abs(a.z()) < 2 - 3 * mesh.MeanEdgeLength())
      {
        EXPECT_TRUE(line.Closed) << a.transpose();
      }
      else if (line.Family != circles)
      {
        EXPECT_EQ(line.StartTermination, kBoundary);
        EXPECT_EQ(line.EndTermination, kBoundary);
      }
    }
    std::cout << "cylinder " << (exact ? "exact" : "jet") << ": deviation " << worst / r << " r\n  "
              << Describe(result) << "\n";
    EXPECT_LT(worst, (exact ? 1e-3 : 2e-2) * r);
    EXPECT_EQ(CountSameFamilyCrossings(mesh, result), 0);
    EXPECT_LT(LargestDistanceFromFaces(mesh, result), 1e-6 * mesh.MeanEdgeLength());
    EXPECT_LT(result.UncoveredFraction[0], 0.02);
    EXPECT_LT(result.UncoveredFraction[1], 0.02);
  }
}

// Ellipsoid with its four umbilics: lines start on the separatrices, stop at umbilic faces,
// follow the exact directions, never cross, and cover the surface.
TEST(CurvatureLines, EllipsoidNetworkAroundUmbilics)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (const bool exact : { true, false })
  {
    const LineTracingResult result =
      Trace(mesh, exact ? TruthField(*surface, mesh) : EstimateCurvature(mesh));
    SCOPED_TRACE(std::string(exact ? "exact: " : "jet: ") + Describe(result));
    int separatrixLines = 0, umbilicEnds = 0;
    for (const TracedLine& line : result.Lines)
    {
      separatrixLines += line.Seed == kSeedSeparatrix;
      umbilicEnds +=
        (line.StartTermination == kUmbilicFace) + (line.EndTermination == kUmbilicFace);
    }
    EXPECT_GE(separatrixLines, 2);
    EXPECT_GE(umbilicEnds, 4);
    const double angle = MedianAngleToTruth(result, *surface);
    std::cout << "ellipsoid " << (exact ? "exact" : "jet") << ": median angle to the exact "
              << "directions " << angle << " degrees, " << separatrixLines
              << " separatrix lines\n  " << Describe(result) << "\n";
    EXPECT_LT(angle, exact ? 0.5 : 1.0);
    EXPECT_EQ(CountSameFamilyCrossings(mesh, result), 0);
    EXPECT_LT(LargestDistanceFromFaces(mesh, result), 1e-6 * mesh.MeanEdgeLength());
    EXPECT_LT(result.UncoveredFraction[0], 0.02);
    EXPECT_LT(result.UncoveredFraction[1], 0.02);
  }
}

// A constant target spacing on a saddle (no umbilics): neighbouring lines are evenly spaced
// (std / mean < 0.25) and cover the surface.
TEST(CurvatureLines, ConstantSpacingIsEven)
{
  const auto surface = MakeSaddle(1.5, 1.5);
  const GeneratedMesh generated = surface->Mesh(30000, 11);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  LineTracingOptions options;
  options.Spacing = 0.12;
  const LineTracingResult result = Trace(mesh, EstimateCurvature(mesh), options);
  SCOPED_TRACE(Describe(result));
  for (int family = 1; family <= 2; ++family)
  {
    double mean = 0, deviation = 0;
    NeighbourSpacing(result, family, 3 * options.Spacing, mean, deviation);
    std::cout << "family " << family << ": spacing " << mean << " +- " << deviation << " ("
              << deviation / mean << ")\n";
    EXPECT_LT(deviation / mean, 0.25);
    EXPECT_NEAR(mean, options.Spacing, 0.3 * options.Spacing);
    EXPECT_LT(result.UncoveredFraction[family - 1], 0.02);
  }
  EXPECT_EQ(CountSameFamilyCrossings(mesh, result), 0);
}

// The relative network (non-orthogonal directions) on an ellipsoid with an ellipsoidal R.
TEST(CurvatureLines, RelativeNetworkFollowsTheRelativeDirections)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField classical = TruthField(*surface, mesh);
  const auto sphere = RelativeSphere::Ellipsoid(1, 1.6, 0.7);
  const RelativeCurvatureField relative = ComputeRelativeCurvature(classical, *sphere);
  const PrincipalFieldView field{ classical.Normals, relative.Curvatures, relative.Directions1,
    relative.Directions2, relative.Valid, 1.0 };
  const PrincipalFieldView view{ classical.Normals, classical.Curvatures, classical.Directions1,
    classical.Directions2, classical.Valid };
  const UmbilicResult umbilics = DetectUmbilics(mesh, field);
  const LineTracingResult result = TraceCurvatureLines(mesh, field, view, umbilics.Umbilics);
  SCOPED_TRACE(Describe(result));
  ASSERT_GT(result.NumLines[0], 10);
  ASSERT_GT(result.NumLines[1], 10);
  // Each segment against the relative direction at the nearest corner of its face.
  std::vector<double> angles;
  for (const TracedLine& line : result.Lines)
  {
    for (std::size_t i = 0; i + 1 < line.Points.size(); ++i)
    {
      const Eigen::Vector3d t = (line.Points[i + 1] - line.Points[i]).normalized();
      const Face& face = mesh.GetFace(line.Faces[i]);
      Index nearest = face[0];
      for (const Index v : face)
      {
        if ((mesh.Point(v) - line.Points[i]).norm() < (mesh.Point(nearest) - line.Points[i]).norm())
        {
          nearest = v;
        }
      }
      const Eigen::Vector3d e =
        line.Family == 1 ? relative.Directions1.col(nearest) : relative.Directions2.col(nearest);
      angles.push_back(std::acos(std::min(1.0, std::abs(t.dot(e)))) * 180 / kPi);
    }
  }
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  std::cout << "relative: median angle to the relative directions " << angles[angles.size() / 2]
            << " degrees\n  " << Describe(result) << "\n";
  EXPECT_LT(angles[angles.size() / 2], 1.0);
  EXPECT_EQ(CountSameFamilyCrossings(mesh, result), 0);
  EXPECT_LT(result.UncoveredFraction[0], 0.02);
  EXPECT_LT(result.UncoveredFraction[1], 0.02);
}

// A user seed with one family and one line: the line goes through the seed.
TEST(CurvatureLines, UserSeedStartsTheLine)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(5000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  LineTracingOptions options;
  options.Initial = InitialSeeds::Anisotropic;
  options.MaximumLines = 1;
  const Eigen::Vector3d seed(0.3, 1.2, 0.79);
  const LineTracingResult result =
    Trace(mesh, TruthField(*surface, mesh), options, { UserSeed{ seed, 2 } });
  ASSERT_EQ(result.Lines.size(), 1u);
  EXPECT_EQ(result.Lines[0].Family, 2);
  EXPECT_EQ(result.Lines[0].Seed, kSeedUser);
  double nearest = 1e300;
  for (const Eigen::Vector3d& p : result.Lines[0].Points)
  {
    nearest = std::min(nearest, (p - seed).norm());
  }
  EXPECT_LT(nearest, 0.1);
}

// A plane is isotropic everywhere: no lines, no error.
TEST(CurvatureLines, FlatDiscHasNoLines)
{
  const auto surface = MakeSaddle(1e9, 1);
  const GeneratedMesh generated = surface->Mesh(2000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const LineTracingResult result = Trace(mesh, EstimateCurvature(mesh));
  EXPECT_TRUE(result.Lines.empty());
}

TEST(CurvatureLines, BadInputIsAnInputError)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(2000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = TruthField(*surface, mesh);
  const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
    field.Directions2, field.Valid };
  CurvatureField small(10);
  const PrincipalFieldView wrong{ small.Normals, small.Curvatures, small.Directions1,
    small.Directions2, small.Valid };
  EXPECT_THROW(TraceCurvatureLines(mesh, wrong, view, {}), InputError);
  EXPECT_THROW(TraceCurvatureLines(mesh, view, wrong, {}), InputError);
  LineTracingOptions options;
  options.StopFactor = 0;
  EXPECT_THROW(TraceCurvatureLines(mesh, view, view, {}, options), InputError);
  options = {};
  options.Epsilon = std::nan("");
  EXPECT_THROW(TraceCurvatureLines(mesh, view, view, {}, options), InputError);
  EXPECT_THROW(TraceCurvatureLines(
                 mesh, view, view, {}, {}, { UserSeed{ Eigen::Vector3d(std::nan(""), 0, 0), 0 } }),
    InputError);
  int calls = 0;
  EXPECT_THROW(
    TraceCurvatureLines(mesh, view, view, {}, {}, {}, [&](double) { return ++calls < 3; }),
    CancelledError);
}

// The tracing is sequential; the parallel parts write per element: 1 and 2 threads agree
// bitwise.
TEST(CurvatureLines, ThreadCountDoesNotChangeTheLines)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(5000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = EstimateCurvature(mesh);
  SetThreadCount(1);
  const LineTracingResult one = Trace(mesh, field);
  SetThreadCount(2);
  const LineTracingResult two = Trace(mesh, field);
  SetThreadCount(0);
  ASSERT_EQ(one.Lines.size(), two.Lines.size());
  for (std::size_t l = 0; l < one.Lines.size(); ++l)
  {
    ASSERT_EQ(one.Lines[l].Points, two.Lines[l].Points);
    ASSERT_EQ(one.Lines[l].Faces, two.Lines[l].Faces);
  }
  EXPECT_EQ(one.UncoveredFraction, two.UncoveredFraction);
}

} // namespace
} // namespace pqmesh
