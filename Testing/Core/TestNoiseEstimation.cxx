// The noise estimate and the automatic choice of the curvature estimator it drives
// (Curvature/NoiseEstimation.h, CurvatureMethod::Automatic).
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "Curvature/NoiseEstimation.h"
#include "Mesh/VertexNormals.h"
#include "Support/Parallel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace pqmesh
{
namespace
{

TriangleMesh NoisyMesh(
  const testing::AnalyticSurface& surface, int vertices, double sigma, std::uint64_t seed)
{
  GeneratedMesh generated = surface.Mesh(vertices, seed);
  if (sigma > 0)
  {
    testing::AddNormalNoise(generated, surface, sigma, seed + 10);
  }
  return TriangleMesh(generated.Coordinates, generated.Faces);
}

NoiseEstimate Estimate(const TriangleMesh& mesh)
{
  return EstimateNoise(mesh, ComputeVertexNormals(mesh));
}

// Gaussian noise along the normal of 0.02 to 0.3 mean edge lengths on irregular meshes of an
// ellipsoid and a torus: the estimate is within 10% (measured: within 6%, the median's bias
// at 0.3h) whatever the shape and the mesh.
TEST(NoiseEstimation, MatchesTheNormalNoise)
{
  const std::unique_ptr<testing::AnalyticSurface> surfaces[] = { testing::MakeEllipsoid(3, 2, 1),
    testing::MakeTorus(2.0, 0.75) };
  for (const auto& surface : surfaces)
  {
    for (const double sigma : { 0.02, 0.1, 0.3 })
    {
      for (const std::uint64_t seed : { 3, 4 })
      {
        SCOPED_TRACE(surface->Name() + " sigma " + std::to_string(sigma));
        const NoiseEstimate noise = Estimate(NoisyMesh(*surface, 8000, sigma, seed));
        EXPECT_GT(noise.NumSamples, 1500);
        EXPECT_NEAR(noise.Level / sigma, 1.0, 0.1);
      }
    }
  }
}

// On clean meshes the small fits' residual is the surface's fourth-order shape: far below
// noise that matters, and the automatic choice keeps the jet, bit for bit.
TEST(NoiseEstimation, CleanMeshesKeepTheJet)
{
  const std::unique_ptr<testing::AnalyticSurface> surfaces[] = { testing::MakeEllipsoid(3, 2, 1),
    testing::MakeTorus(2.0, 0.75), testing::MakeTwoBumps(), testing::MakeDefaultRoof() };
  for (const auto& surface : surfaces)
  {
    SCOPED_TRACE(surface->Name());
    const TriangleMesh mesh = NoisyMesh(*surface, 8000, 0, 3);
    // Measured: 2.8e-4 (ellipsoid) to 1.7e-3 (the torus, whose tube is 12 edges round).
    EXPECT_LT(Estimate(mesh).Level, 0.003);
    CurvatureChoice choice;
    const CurvatureField automatic = EstimateCurvature(mesh, {}, &choice);
    EXPECT_EQ(choice.Options.Method, CurvatureMethod::JetFit);
    EXPECT_NE(choice.Reason, CurvatureChoiceReason::Noisy);
    EXPECT_DOUBLE_EQ(choice.Scale, 2 * mesh.MeanEdgeLength());
    CurvatureOptions jet;
    jet.Method = CurvatureMethod::JetFit;
    const CurvatureField explicitJet = EstimateCurvature(mesh, jet);
    EXPECT_EQ(automatic.Curvatures, explicitJet.Curvatures);
    EXPECT_EQ(automatic.Directions1, explicitJet.Directions1);
  }
  // Finer meshes of the same surfaces are cleaner still (the residual falls as h^3).
  EXPECT_LT(
    Estimate(NoisyMesh(*testing::MakeEllipsoid(3, 2, 1), 25000, 0, 3)).Level, kCleanNoiseLevel);
}

// Noisy input gets the integral invariants at a radius that grows with the noise, shrunk
// where the mesh is too coarse for it.
TEST(NoiseEstimation, NoisyInputGetsTheIntegralInvariants)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const TriangleMesh mesh = NoisyMesh(*ellipsoid, 8000, 0.1, 3);
  CurvatureChoice choice;
  EstimateCurvature(mesh, {}, &choice);
  EXPECT_EQ(choice.Reason, CurvatureChoiceReason::Noisy);
  EXPECT_EQ(choice.Options.Method, CurvatureMethod::IntegralInvariants);
  EXPECT_EQ(choice.Options.Integral.PatchDegree, 4);
  EXPECT_EQ(choice.Options.Integral.FrameDegree, 3);
  EXPECT_EQ(choice.Options.SmoothingIterations, 2);
  // 13h at this noise, 9.4h measured: the quartic cannot follow the coarse mesh's ellipsoid
  // at 13h to within its noise.
  EXPECT_GE(choice.Options.Integral.RadiusFactor, kMinAutomaticRadiusFactor);
  EXPECT_LT(choice.Options.Integral.RadiusFactor, AutomaticRadiusFactor(choice.Noise.Level));
  EXPECT_NEAR(choice.Scale, choice.Options.Integral.RadiusFactor * mesh.MeanEdgeLength(), 1e-12);
  // The user's smoothing wins.
  CurvatureOptions smoother;
  smoother.SmoothingIterations = 5;
  EstimateCurvature(mesh, smoother, &choice);
  EXPECT_EQ(choice.Options.SmoothingIterations, 5);
  // So does an explicit method.
  CurvatureOptions face;
  face.Method = CurvatureMethod::FaceTensors;
  EstimateCurvature(mesh, face, &choice);
  EXPECT_EQ(choice.Reason, CurvatureChoiceReason::Requested);
  EXPECT_EQ(choice.Options.Method, CurvatureMethod::FaceTensors);
  EXPECT_NEAR(choice.Noise.Level, 0.1, 0.01) << "the noise is estimated whatever the method";
}

TEST(NoiseEstimation, AutomaticRadiusGrowsWithTheNoise)
{
  EXPECT_DOUBLE_EQ(AutomaticRadiusFactor(0.1), 13);
  EXPECT_DOUBLE_EQ(AutomaticRadiusFactor(1e-6), kMinAutomaticRadiusFactor);
  EXPECT_DOUBLE_EQ(AutomaticRadiusFactor(100), 16);
  EXPECT_LT(AutomaticRadiusFactor(0.05), AutomaticRadiusFactor(0.1));
  EXPECT_LT(AutomaticRadiusFactor(0.1), AutomaticRadiusFactor(0.3));
  CurvatureOptions requested;
  EXPECT_EQ(
    ChooseCurvatureOptions(requested, 0.5 * kCleanNoiseLevel).Method, CurvatureMethod::JetFit);
  EXPECT_EQ(ChooseCurvatureOptions(requested, 2 * kCleanNoiseLevel).Method,
    CurvatureMethod::IntegralInvariants);
  EXPECT_EQ(ChooseCurvatureOptions(requested, std::nan("")).Method, CurvatureMethod::JetFit);
  requested.Method = CurvatureMethod::IntegralInvariants;
  requested.Integral.RadiusFactor = 5;
  EXPECT_DOUBLE_EQ(ChooseCurvatureOptions(requested, 0.3).Integral.RadiusFactor, 5);
}

// A surface the mesh resolves too coarsely for the noise radius (the torus's tube is 4 edges
// round here): the residual is shape, not noise, and the jet runs.
TEST(NoiseEstimation, CoarseMeshOfADetailedShapeKeepsTheJet)
{
  const auto torus = testing::MakeTorus(1.0, 0.25);
  const TriangleMesh mesh = NoisyMesh(*torus, 1200, 0, 3);
  CurvatureChoice choice;
  EstimateCurvature(mesh, {}, &choice);
  EXPECT_GT(choice.Noise.Level, kCleanNoiseLevel) << "the fits' residual looks like noise";
  EXPECT_EQ(choice.Reason, CurvatureChoiceReason::Unresolved);
  EXPECT_EQ(choice.Options.Method, CurvatureMethod::JetFit);
}

TEST(NoiseEstimation, NoiseFreeResidualGrowsWithTheRadius)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const TriangleMesh clean = NoisyMesh(*ellipsoid, 8000, 0, 3);
  const TriangleMesh noisy = NoisyMesh(*ellipsoid, 8000, 0.1, 3);
  const double h = clean.MeanEdgeLength();
  const Points cleanNormals = ComputeVertexNormals(clean);
  const Points noisyNormals = ComputeVertexNormals(noisy);
  // Noise alone: the same residual at every radius the quartic follows the surface at.
  const double sigma = Estimate(noisy).Sigma;
  EXPECT_NEAR(MedianFitResidual(noisy, noisyNormals, 6 * h, 4, 500) / sigma, 1.0, 0.1);
  // The shape alone: the residual grows with the radius.
  EXPECT_LT(MedianFitResidual(clean, cleanNormals, 4 * h, 4, 500),
    MedianFitResidual(clean, cleanNormals, 8 * h, 4, 500));
  EXPECT_THROW(MedianFitResidual(clean, cleanNormals, h, 5, 500), InputError);
  EXPECT_THROW(MedianFitResidual(clean, cleanNormals, h, 3, 0), InputError);
  NoiseEstimationOptions tooSmall;
  tooSmall.RadiusFactor = 1;
  EXPECT_THROW(EstimateNoise(clean, cleanNormals, tooSmall), InputError);
}

TEST(NoiseEstimation, DoesNotDependOnTheThreadCount)
{
  const TriangleMesh mesh = NoisyMesh(*testing::MakeTorus(2.0, 0.75), 8000, 0.1, 5);
  const Points normals = ComputeVertexNormals(mesh);
  const NoiseEstimate all = EstimateNoise(mesh, normals);
  SetThreadCount(1);
  const NoiseEstimate one = EstimateNoise(mesh, normals);
  SetThreadCount(0);
  EXPECT_EQ(all.Sigma, one.Sigma);
  EXPECT_EQ(all.NumSamples, one.NumSamples);
}

// Too small to fit anything: no samples, no noise, and the jet.
TEST(NoiseEstimation, TinyMeshHasNoSamples)
{
  Points points(3, 4);
  points << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  const TriangleMesh tetrahedron(points, { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } });
  const NoiseEstimate noise = Estimate(tetrahedron);
  EXPECT_EQ(noise.NumSamples, 0);
  EXPECT_EQ(noise.Sigma, 0);
  EXPECT_EQ(noise.Level, 0);
  CurvatureChoice choice;
  EstimateCurvature(tetrahedron, {}, &choice);
  EXPECT_EQ(choice.Options.Method, CurvatureMethod::JetFit);
}

} // namespace
} // namespace pqmesh
