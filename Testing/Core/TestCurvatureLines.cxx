// Stage 4: networks of curvature lines on irregular meshes of analytic surfaces (exact and
// estimated tensor fields): lines follow the known curvature lines, lie on the mesh, never
// cross within a family, are evenly spaced and cover the surface.
#include "AnalyticSurfaces.h"
#include "CurvatureErrors.h"
#include "CurvatureEstimation.h"
#include "CurvatureLineTracing.h"
#include "Error.h"
#include "LineReport.h"

#include <gtest/gtest.h>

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
      EXPECT_LT(LargestDistanceFromFaces(mesh, result), 1e-9 * r);
    }
  }
}

} // namespace
} // namespace pqmesh
