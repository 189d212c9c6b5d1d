// Stage 3: umbilic points, their type, index and separatrices, regions and cancelled pairs, on
// irregular meshes of analytic surfaces (exact and estimated tensor fields).
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "Relative/RelativeCurvature.h"
#include "Relative/RelativeSphere.h"
#include "Support/Error.h"
#include "Support/Parallel.h"
#include "UmbilicReport.h"
#include "Umbilics/UmbilicDetection.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <numeric>
#include <random>
#include <sstream>

namespace pqmesh
{
namespace
{

using namespace testing;

constexpr double kHalf = 0.5;

// Exact and estimated (jet) fields on an irregular 20k-vertex ellipsoid: exactly four wedges, each
// within half a mean edge length of its analytic position, one separatrix each (lemons).
TEST(Umbilics, EllipsoidHasFourWedges)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const double h = mesh.MeanEdgeLength();
  for (const bool exact : { true, false })
  {
    for (const UmbilicDetection method :
      { UmbilicDetection::LineFieldIndex, UmbilicDetection::BarycentricSolve })
    {
      UmbilicOptions options;
      options.Detection = method;
      const UmbilicResult result = Detect(
        mesh, exact ? testing::TruthField(*surface, mesh) : EstimateCurvature(mesh), options);
      SCOPED_TRACE(std::string(exact ? "exact" : "jet") + ": " + Describe(result));
      EXPECT_EQ(result.Umbilics.size(), 4u);
      EXPECT_EQ(Count(result, kWedge), 4);
      EXPECT_TRUE(result.Regions.empty());
      EXPECT_TRUE(result.CancelledPairs.empty());
      EXPECT_DOUBLE_EQ(result.IndexSum, 2.0);
      EXPECT_LT(WorstPositionError(result, surface->Umbilics()), (exact ? 0.1 : kHalf) * h);
      for (const Umbilic& u : result.Umbilics)
      {
        EXPECT_EQ(u.IndexValue, 0.5);
        EXPECT_EQ(u.NumSeparatrices, 1);
        EXPECT_LT(u.Residual, 1e-12);
        EXPECT_NEAR(u.Barycentric.sum(), 1.0, 1e-12);
        EXPECT_GE(u.Barycentric.minCoeff(), 0.0);
        // The separatrix is tangent to the surface and, for a lemon on the ellipsoid, runs
        // in the plane of the longest and shortest axes (y = 0).
        const Eigen::Vector3d n = surface->TruthAt(u.Position).Normal;
        EXPECT_LT(std::abs(u.Separatrices[0].dot(n)), 0.05);
        EXPECT_LT(std::abs(u.Separatrices[0].y()), 0.1);
      }
    }
  }
}

// A nearly round ellipsoid is isotropic within a wide disc around each umbilic (the anisotropy
// grows slowly): still four points, not four regions, at any resolution.
TEST(Umbilics, WideIsotropicDiscsAroundUmbilicsArePoints)
{
  const auto surface = MakeEllipsoid(1.1, 1.0, 0.95);
  for (const int vertices : { 5000, 40000 })
  {
    const GeneratedMesh generated = surface->Mesh(vertices, 2);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const UmbilicResult result = Detect(mesh, TruthField(*surface, mesh));
    SCOPED_TRACE(Describe(result));
    EXPECT_EQ(Count(result, kWedge), 4);
    EXPECT_TRUE(result.Regions.empty());
    EXPECT_LT(WorstPositionError(result, surface->Umbilics()), 0.5 * mesh.MeanEdgeLength());
  }
}

// The separatrix of a lemon is a line of family 1: e1 points along it just beside the umbilic.
TEST(Umbilics, SeparatrixIsAlongItsFamily)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(20000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const UmbilicResult result = Detect(mesh, testing::TruthField(*surface, mesh));
  ASSERT_EQ(result.Umbilics.size(), 4u);
  for (const Umbilic& u : result.Umbilics)
  {
    const Eigen::Vector3d step = u.Position + 0.05 * u.Separatrices[0];
    const testing::SurfaceTruth truth = surface->TruthAt(step);
    EXPECT_GT(std::abs(truth.E1.dot(u.Separatrices[0])), 0.95) << u.Position.transpose();
  }
}

// Torus and cylinder: no umbilics; the torus' indices add up to its Euler characteristic 0.
TEST(Umbilics, TorusAndCylinderHaveNone)
{
  for (const auto& surface : { testing::MakeTorus(2, 0.7), testing::MakeCylinder(1, 4) })
  {
    const GeneratedMesh generated = surface->Mesh(8000, 2);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    for (const bool exact : { true, false })
    {
      const UmbilicResult result =
        Detect(mesh, exact ? testing::TruthField(*surface, mesh) : EstimateCurvature(mesh));
      SCOPED_TRACE(surface->Name() + ": " + Describe(result));
      EXPECT_TRUE(result.Umbilics.empty());
      EXPECT_TRUE(result.Regions.empty());
      EXPECT_DOUBLE_EQ(result.IndexSum, 0.0);
    }
  }
}

// Monkey saddle: one trisector at the flat point, with three separatrices 120° apart.
TEST(Umbilics, MonkeySaddleHasOneTrisector)
{
  const auto surface = testing::MakeMonkeySaddle(0.3, 1.0);
  const GeneratedMesh generated = surface->Mesh(6000, 4);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const double h = mesh.MeanEdgeLength();
  for (const bool exact : { true, false })
  {
    const UmbilicResult result =
      Detect(mesh, exact ? testing::TruthField(*surface, mesh) : EstimateCurvature(mesh));
    SCOPED_TRACE(Describe(result));
    ASSERT_EQ(result.Umbilics.size(), 1u);
    const Umbilic& u = result.Umbilics[0];
    EXPECT_EQ(u.Type, kTrisector);
    EXPECT_EQ(u.IndexValue, -0.5);
    EXPECT_LT(u.Position.norm(), kHalf * h);
    ASSERT_EQ(u.NumSeparatrices, 3);
    for (int i = 0; i < 3; ++i)
    {
      const double cosine = u.Separatrices[i].dot(u.Separatrices[(i + 1) % 3]);
      EXPECT_NEAR(cosine, -0.5, exact ? 0.05 : 0.15);
    }
    EXPECT_TRUE(result.Regions.empty());
  }
}

// A sphere is one umbilic region (its index 2 inside), no isolated points; so is a flat disc.
TEST(Umbilics, SphereAndPlaneAreRegions)
{
  const auto sphere = testing::MakeSphere(1.5);
  const GeneratedMesh generated = sphere->Mesh(5000, 6);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const UmbilicResult result = Detect(mesh, EstimateCurvature(mesh));
  SCOPED_TRACE(Describe(result));
  EXPECT_TRUE(result.Umbilics.empty());
  ASSERT_EQ(result.Regions.size(), 1u);
  EXPECT_EQ(static_cast<Index>(result.Regions[0].Faces.size()), mesh.NumFaces());
  EXPECT_NEAR(result.Regions[0].Area, mesh.TotalArea(), 1e-9 * mesh.TotalArea());
  EXPECT_DOUBLE_EQ(result.Regions[0].IndexSum, 2.0);
  EXPECT_LT(result.Regions[0].Centroid.norm(), 0.01);

  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  const GeneratedMesh flat = disc->Mesh(3000, 1);
  const TriangleMesh plane(flat.Coordinates, flat.Faces);
  const UmbilicResult planar = Detect(plane, EstimateCurvature(plane));
  EXPECT_TRUE(planar.Umbilics.empty()) << Describe(planar);
  ASSERT_EQ(planar.Regions.size(), 1u);
  EXPECT_EQ(static_cast<Index>(planar.Regions[0].Faces.size()), plane.NumFaces());

  UmbilicOptions noRegions;
  noRegions.RegionThreshold = 0;
  const UmbilicResult points = Detect(mesh, EstimateCurvature(mesh), noRegions);
  EXPECT_TRUE(points.Regions.empty());
  EXPECT_DOUBLE_EQ(points.IndexSum, 2.0); // the noise of the directions, as points and pairs
}

// Poincaré–Hopf: on random smooth closed surfaces the indices add up to the Euler characteristic,
// for any number of threads (noisy ones: TestUmbilicAccuracy.cxx).
TEST(Umbilics, IndicesAddUpToEulerCharacteristic)
{
  for (const int genus : { 0, 1 })
  {
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
      const TriangleMesh mesh = RandomBlob(genus, seed, 6000);
      const CurvatureField field = EstimateCurvature(mesh);
      const UmbilicResult result = Detect(mesh, field);
      SCOPED_TRACE("genus " + std::to_string(genus) + " seed " + std::to_string(seed) + ": " +
                   Describe(result));
      EXPECT_EQ(result.NumSkippedFaces, 0);
      EXPECT_DOUBLE_EQ(result.IndexSum, 2.0 - 2 * genus);
      const std::vector<double> indices = FaceLineFieldIndices(mesh,
        { field.Normals, field.Curvatures, field.Directions1, field.Directions2, field.Valid });
      EXPECT_DOUBLE_EQ(std::accumulate(indices.begin(), indices.end(), 0.0), 2.0 - 2 * genus);
      SetThreadCount(1);
      const UmbilicResult single = Detect(mesh, field);
      SetThreadCount(0);
      ASSERT_EQ(single.Umbilics.size(), result.Umbilics.size());
      for (std::size_t i = 0; i < result.Umbilics.size(); ++i)
      {
        EXPECT_EQ(single.Umbilics[i].Position, result.Umbilics[i].Position);
      }
    }
  }
}

// Relative fields: R = unit sphere gives the classical result; S = s·R is one region covering S;
// an ellipsoid relative to a sphere-like R still has four wedges (the 3×2 system, residual small).
TEST(Umbilics, RelativeFields)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(10000, 8);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = EstimateCurvature(mesh);
  const UmbilicResult classical = Detect(mesh, field);
  const RelativeCurvatureField unit = ComputeRelativeCurvature(field, *RelativeSphere::Sphere(1));
  const UmbilicResult relative = DetectRelative(mesh, field, unit, 1.0);
  ASSERT_EQ(relative.Umbilics.size(), classical.Umbilics.size());
  for (std::size_t i = 0; i < classical.Umbilics.size(); ++i)
  {
    EXPECT_EQ(relative.Umbilics[i].Face, classical.Umbilics[i].Face);
    EXPECT_LT((relative.Umbilics[i].Position - classical.Umbilics[i].Position).norm(), 1e-9);
    EXPECT_EQ(relative.Umbilics[i].Type, classical.Umbilics[i].Type);
  }

  // S = s R: every point is a relative umbilic.
  const auto ellipsoid = RelativeSphere::Ellipsoid(3, 2, 1);
  const RelativeCurvatureField same =
    ComputeRelativeCurvature(testing::TruthField(*surface, mesh), *ellipsoid);
  const UmbilicResult all = DetectRelative(mesh, field, same, 2.0);
  EXPECT_TRUE(all.Umbilics.empty()) << Describe(all);
  ASSERT_EQ(all.Regions.size(), 1u);
  EXPECT_EQ(static_cast<Index>(all.Regions[0].Faces.size()), mesh.NumFaces());

  // A slightly stretched R moves the umbilics but keeps four wedges, found by least squares.
  const auto stretched = RelativeSphere::Ellipsoid(1.1, 1.0, 0.95);
  const RelativeCurvatureField moved = ComputeRelativeCurvature(field, *stretched);
  for (const UmbilicDetection method :
    { UmbilicDetection::LineFieldIndex, UmbilicDetection::BarycentricSolve })
  {
    UmbilicOptions options;
    options.Detection = method;
    const UmbilicResult result = DetectRelative(mesh, field, moved, 1.0, options);
    SCOPED_TRACE(Describe(result));
    EXPECT_EQ(Count(result, kWedge), 4);
    EXPECT_DOUBLE_EQ(result.IndexSum, 2.0);
    for (const Umbilic& u : result.Umbilics)
    {
      EXPECT_LT(u.Residual, 0.05);
    }
  }
}

// The relative δ: its sign is the index of a non-symmetric linear deviator P D P⁻¹ (D symmetric,
// P positive definite), which is how relative deviators arise. Checked against the winding
// number of the eigenvector field around the origin.
TEST(Umbilics, RelativeDeltaSignIsTheIndex)
{
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    const double a = normal(random), b = normal(random), c = normal(random), d = normal(random);
    Eigen::Matrix2d q;
    q << normal(random), normal(random), normal(random), normal(random);
    const Eigen::Matrix2d p = q * q.transpose() + 0.3 * Eigen::Matrix2d::Identity();
    // Deviator at (x, y) and its eigenvector of the positive eigenvalue.
    const auto deviator = [&](double x, double y)
    {
      Eigen::Matrix2d m;
      m << a * x + b * y, c * x + d * y, c * x + d * y, -(a * x + b * y);
      return Eigen::Matrix2d(p * m * p.inverse());
    };
    double turn = 0, previous = 0;
    for (int i = 0; i <= 4000; ++i)
    {
      const double t = 2 * 3.14159265358979323846 * i / 4000;
      const Eigen::EigenSolver<Eigen::Matrix2d> eigen(deviator(std::cos(t), std::sin(t)));
      int k = eigen.eigenvalues()[0].real() > eigen.eigenvalues()[1].real() ? 0 : 1;
      const Eigen::Vector2d e = eigen.eigenvectors().col(k).real();
      double angle = std::atan2(e.y(), e.x());
      if (i > 0)
      {
        double step = angle - previous;
        step -= 3.14159265358979323846 * std::round(step / 3.14159265358979323846);
        turn += step;
      }
      previous = angle;
    }
    // The linear coefficients of P D P⁻¹ as ClassifyInFace reads them: α, γ (upper right), β.
    const Eigen::Matrix2d dx = deviator(1, 0), dy = deviator(0, 1);
    const double ra = dx(0, 0), rb = dy(0, 0), rc = dx(1, 0), rd = dy(1, 0), re = dx(0, 1),
                 rf = dy(0, 1);
    const double delta = ra * 0.5 * (rd + rf) - rb * 0.5 * (rc + re);
    const double index = turn / (2 * 3.14159265358979323846);
    const Eigen::Vector2d radii = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p).eigenvalues();
    if (std::abs(a * d - b * c) < 0.05 || radii[1] > 20 * radii[0])
    {
      continue; // nearly degenerate: the sampled winding turns too fast to be unwrapped
    }
    ++checked;
    EXPECT_NEAR(std::abs(index), 0.5, 1e-6);
    EXPECT_EQ(delta > 0, index > 0) << "trial " << trial;
  }
  EXPECT_GT(checked, 150);
}

// Manual umbilics (remark 6.4) are put on the nearest face, classified there, marked manual and
// not counted in the index sum; bad options and mismatched fields are typed errors.
TEST(Umbilics, ManualUmbilicsAndErrors)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(5000, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = EstimateCurvature(mesh);
  const Eigen::Vector3d picked(0.1, 0.05, 1.2); // near the top, off the surface
  const UmbilicResult result = Detect(mesh, field, {}, { picked });
  ASSERT_EQ(result.Umbilics.size(), 5u);
  const Umbilic& manual = result.Umbilics.back();
  EXPECT_TRUE(manual.Manual);
  EXPECT_LT(manual.Position.z(), 1.0 + 1e-9);
  EXPECT_GT(manual.Position.z(), 0.95);
  EXPECT_DOUBLE_EQ(result.IndexSum, 2.0);

  EXPECT_THROW(Detect(mesh, field, {}, { Eigen::Vector3d(NAN, 0, 0) }), InputError);

  // An unreferenced vertex nearest to the picked point does not lose it.
  GeneratedMesh extra = generated;
  extra.Coordinates.conservativeResize(3, extra.Coordinates.cols() + 1);
  extra.Coordinates.col(extra.Coordinates.cols() - 1) = picked;
  const TriangleMesh withIsolated(extra.Coordinates, extra.Faces);
  const CurvatureField extraField = EstimateCurvature(withIsolated);
  const UmbilicResult kept = Detect(withIsolated, extraField, {}, { picked });
  ASSERT_FALSE(kept.Umbilics.empty());
  EXPECT_TRUE(kept.Umbilics.back().Manual) << testing::Describe(kept);
  EXPECT_LT(kept.Umbilics.back().Position.z(), 1.0 + 1e-9);
  UmbilicOptions bad;
  bad.RegionThreshold = -1;
  EXPECT_THROW(Detect(mesh, field, bad), InputError);
  const CurvatureField wrong(mesh.NumVertices() - 1);
  EXPECT_THROW(Detect(mesh, wrong), InputError);
}

// Invalid tensors are skipped, never read.
TEST(Umbilics, InvalidVerticesAreSkipped)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(5000, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  CurvatureField field = EstimateCurvature(mesh);
  field.SetInvalid(0, field.Normals.col(0));
  field.Curvatures(0, 0) = NAN;
  const UmbilicResult result = Detect(mesh, field);
  EXPECT_EQ(result.NumSkippedFaces, static_cast<Index>(mesh.VertexFaces(0).size()));
  for (const Umbilic& u : result.Umbilics)
  {
    EXPECT_TRUE(u.Position.allFinite());
  }
}

} // namespace
} // namespace pqmesh
