// Stage 3 under noise: the umbilics of integral-invariant tensors of noisy meshes (slow: the
// estimates use 12-edge radii).
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "Fields/ConjugateLineField.h"
#include "UmbilicReport.h"

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

using namespace testing;

/// curvature.md's recommendation for noise of 0.1 mean edge lengths.
CurvatureOptions NoiseOptions()
{
  CurvatureOptions ii;
  ii.Method = CurvatureMethod::IntegralInvariants;
  ii.Integral.PatchDegree = 4;
  ii.Integral.RadiusFactor = 12;
  ii.SmoothingIterations = 2;
  return ii;
}

// Noise of 0.1 mean edge lengths on the ellipsoid, integral-invariant tensor as curvature.md
// recommends for that noise: still exactly four wedges once the pairs the noise makes cancel.
TEST(Umbilics, NoisyEllipsoidKeepsFourWedges)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  for (std::uint64_t seed : { 3, 4 })
  {
    GeneratedMesh generated = surface->Mesh(20000, seed);
    AddNormalNoise(generated, *surface, 0.1, seed + 4);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const UmbilicResult result = Detect(mesh, EstimateCurvature(mesh, NoiseOptions()));
    SCOPED_TRACE(Describe(result));
    EXPECT_EQ(result.Umbilics.size(), 4u);
    EXPECT_EQ(Count(result, kWedge), 4);
    EXPECT_DOUBLE_EQ(result.IndexSum, 2.0);
    // Noise moves them by a few edges (the estimate's radius is 12 h), not more.
    EXPECT_LT(WorstPositionError(result, surface->Umbilics()), 8 * mesh.MeanEdgeLength());
  }
}

// Default options on the noisy ellipsoid of the issue (20,000 vertices, noise of 0.1 and 0.3
// mean edge lengths): the curvature's automatic choice alone gives the four wedges, and the
// smooth line field of the pair four singularities (the 2-ring jet: over 100 umbilics).
TEST(Umbilics, NoisyEllipsoidDefaultsKeepFourWedges)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  for (const double sigma : { 0.1, 0.3 })
  {
    for (std::uint64_t seed : { 3, 4 })
    {
      GeneratedMesh generated = surface->Mesh(20000, seed);
      AddNormalNoise(generated, *surface, sigma, seed + 4);
      const TriangleMesh mesh(generated.Coordinates, generated.Faces);
      const CurvatureField field = EstimateCurvature(mesh);
      const UmbilicResult result = Detect(mesh, field);
      SCOPED_TRACE("sigma " + std::to_string(sigma) + ": " + Describe(result));
      EXPECT_EQ(result.Umbilics.size(), 4u);
      EXPECT_EQ(Count(result, kWedge), 4);
      EXPECT_DOUBLE_EQ(result.IndexSum, 2.0);
      EXPECT_LT(WorstPositionError(result, surface->Umbilics()), 8 * mesh.MeanEdgeLength());
      const ConjugateLineFieldResult pair = ComputeConjugateLineField(mesh, field, field);
      EXPECT_EQ(pair.Smooth.SingularFaces.size(), 4u);
      CurvatureOptions jet;
      jet.Method = CurvatureMethod::JetFit;
      EXPECT_GT(Detect(mesh, EstimateCurvature(mesh, jet)).Umbilics.size(), 100u)
        << "the 2-ring jet on this noise (236 at 0.1h, seed 0)";
    }
  }
}

// The index sum stays the Euler characteristic on noisy blobs.
TEST(Umbilics, NoisyBlobsKeepTheirIndexSum)
{
  for (const int genus : { 0, 1 })
  {
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
      const TriangleMesh noisy = RandomBlob(genus, seed, 6000, 0.1);
      const UmbilicResult rough = Detect(noisy, EstimateCurvature(noisy, NoiseOptions()));
      EXPECT_DOUBLE_EQ(rough.IndexSum, 2.0 - 2 * genus) << Describe(rough);
    }
  }
}

} // namespace
} // namespace pqmesh
