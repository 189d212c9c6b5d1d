// The embedded default surface: size, topology, reproducibility, and the features Documentation/index.md
// asks for (hills, saddles, a near-umbilic region, a curved boundary).
#include "AnalyticSurfaces.h"
#include "DefaultSurface.h"
#include "Mesh/TriangleMesh.h"

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

TEST(DefaultSurface, SizeTopologyAndReproducibility)
{
  const GeneratedMesh generated = MakeDefaultSurface();
  ValidationReport report;
  const TriangleMesh mesh(generated.Coordinates, generated.Faces, {}, &report);
  EXPECT_TRUE(report.Issues.empty());
  EXPECT_GE(mesh.NumFaces(), 20000);
  EXPECT_LE(mesh.NumFaces(), 50000);
  EXPECT_EQ(mesh.NumComponents(), 1);
  EXPECT_EQ(mesh.BoundaryLoops().size(), 1u);
  EXPECT_EQ(mesh.EulerCharacteristic(), 1);
  const Eigen::Vector3d size = mesh.BoundingBox().sizes();
  EXPECT_GT(size.x(), 25.0);
  EXPECT_GT(size.y(), 15.0);
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    ASSERT_GT(mesh.FaceNormal(f).z(), 0.0) << "faces point up";
  }
  const GeneratedMesh again = MakeDefaultSurface();
  EXPECT_EQ(again.Faces, generated.Faces);
  EXPECT_EQ(again.Coordinates, generated.Coordinates);
  DefaultSurfaceOptions coarse;
  coarse.EdgeLength = 0.5;
  EXPECT_LT(MakeDefaultSurface(coarse).Faces.size(), generated.Faces.size() / 5);
}

TEST(DefaultSurface, HasHillsSaddlesAndANearUmbilicRegion)
{
  const auto roof = testing::MakeDefaultRoof();
  const GeneratedMesh generated = MakeDefaultSurface();
  int elliptic = 0, hyperbolic = 0, nearUmbilic = 0;
  double maxCurvature = 0;
  for (Eigen::Index v = 0; v < generated.Coordinates.cols(); ++v)
  {
    const testing::SurfaceTruth t = roof->TruthAt(generated.Coordinates.col(v));
    maxCurvature = std::max({ maxCurvature, std::abs(t.K1), std::abs(t.K2) });
    elliptic += t.Gauss() > 1e-4 ? 1 : 0;
    hyperbolic += t.Gauss() < -1e-4 ? 1 : 0;
  }
  for (Eigen::Index v = 0; v < generated.Coordinates.cols(); ++v)
  {
    const testing::SurfaceTruth t = roof->TruthAt(generated.Coordinates.col(v));
    nearUmbilic += (t.K1 - t.K2) < 0.02 * maxCurvature && t.Gauss() > 0 ? 1 : 0;
  }
  const double n = static_cast<double>(generated.Coordinates.cols());
  EXPECT_GT(elliptic / n, 0.2) << "hills";
  EXPECT_GT(hyperbolic / n, 0.1) << "saddles";
  EXPECT_GT(nearUmbilic, 20) << "a near-umbilic region, not just a point";
  EXPECT_LT(nearUmbilic / n, 0.1);
  // The top of the round hill is nearly, not exactly, umbilic.
  const testing::SurfaceTruth top =
    roof->TruthAt(Eigen::Vector3d(-6, -1, DefaultRoofHeight(-6, -1).Value));
  EXPECT_GT(top.K1, 0);
  EXPECT_LT((top.K1 - top.K2) / top.K1, 0.1);
}

} // namespace
} // namespace pqmesh
