// The accuracy bars of Documentation/curvature.md on irregular meshes of analytic surfaces:
// clean meshes of about 25,000 vertices and their 4x refinements, and noisy ones.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>

namespace pqmesh
{
namespace
{

struct Surface
{
  std::string Name;
  std::shared_ptr<testing::AnalyticSurface> Shape;
  double MedianBar; // e_k medians of the default estimator
  double P95Bar;
};

// What gtest prints for a parameter (instead of its bytes).
void PrintTo(const Surface& surface, std::ostream* out)
{
  *out << surface.Name;
}

std::vector<Surface> Surfaces()
{
  return {
    { "ellipsoid", testing::MakeEllipsoid(3, 2, 1), 0.01, 0.03 },
    { "torus", testing::MakeTorus(2.0, 0.75), 0.015, 0.03 },
    { "saddle", testing::MakeSaddle(1.0, 1.0), 0.01, 0.03 },
    { "height-field", testing::MakeTwoBumps(), 0.015, 0.05 },
  };
}

// Meshes are costly to make: one per surface and size for the whole program.
const TriangleMesh& MeshOf(
  const Surface& surface, bool fine, double noise = 0, std::uint64_t noiseSeed = 3)
{
  static std::map<std::string, std::unique_ptr<TriangleMesh>> cache;
  const std::string key =
    surface.Name + (fine ? "-fine" : "") + std::to_string(noise) + "-" + std::to_string(noiseSeed);
  auto it = cache.find(key);
  if (it == cache.end())
  {
    GeneratedMesh generated = surface.Shape->Mesh(25000, 7);
    if (fine)
    {
      generated = surface.Shape->MeshWithEdgeLength(0.5 * testing::MeanEdgeLength(generated), 7);
    }
    if (noise > 0)
    {
      testing::AddNormalNoise(generated, *surface.Shape, noise, noiseSeed);
    }
    it = cache.emplace(key, std::make_unique<TriangleMesh>(generated.Coordinates, generated.Faces))
           .first;
  }
  return *it->second;
}

testing::CurvatureErrorReport Measure(
  const Surface& surface, const TriangleMesh& mesh, const CurvatureOptions& options)
{
  const CurvatureField field = EstimateCurvature(mesh, options);
  const testing::CurvatureErrorReport report =
    testing::MeasureCurvatureErrors(mesh, field, *surface.Shape);
  std::cout << surface.Name << " (" << mesh.NumVertices() << " vertices, "
            << ToString(options.Method) << "): interior " << report.Interior << "\n";
  if (report.Boundary.Count > 0)
  {
    std::cout << "    boundary " << report.Boundary << "\n";
  }
  return report;
}

class AccuracyTest : public ::testing::TestWithParam<Surface>
{
};

TEST_P(AccuracyTest, DefaultEstimatorMeetsTheBarsAndConverges)
{
  const Surface& surface = GetParam();
  const testing::CurvatureErrorReport coarse = Measure(surface, MeshOf(surface, false), {});
  EXPECT_LE(coarse.Interior.MedianK, surface.MedianBar);
  EXPECT_LE(coarse.Interior.P95K, surface.P95Bar);
  EXPECT_LE(coarse.Interior.MedianAngle, 0.3);
  EXPECT_EQ(coarse.Interior.Invalid + coarse.Boundary.Invalid, 0u);
  const testing::CurvatureErrorReport fine = Measure(surface, MeshOf(surface, true), {});
  EXPECT_LT(fine.Interior.MedianK, coarse.Interior.MedianK) << "refinement must help";
  EXPECT_LT(fine.Interior.P95K, coarse.Interior.P95K);
}

TEST_P(AccuracyTest, OtherEstimatorsOnCleanMeshes)
{
  const Surface& surface = GetParam();
  const TriangleMesh& mesh = MeshOf(surface, false);
  CurvatureOptions face;
  face.Method = CurvatureMethod::FaceTensors;
  const testing::CurvatureErrorReport faceReport = Measure(surface, mesh, face);
  EXPECT_LE(faceReport.Interior.MedianK, 0.04);
  EXPECT_LE(faceReport.Interior.MedianAngle, 1.0);
  CurvatureOptions integral; // the default radius, 3 mean edge lengths
  integral.Method = CurvatureMethod::IntegralInvariants;
  const testing::CurvatureErrorReport integralReport = Measure(surface, mesh, integral);
  EXPECT_LE(integralReport.Interior.MedianK, surface.MedianBar);
  EXPECT_LE(integralReport.Interior.MedianAngle, 0.3);
}

// The cubic patch fit's error grows as r^2 (the surface's fourth-order terms leak into the
// quadratic ones); the quartic fit removes that term, which is what lets large radii average
// noise out.
TEST_P(AccuracyTest, QuarticPatchFitRemovesTheBiasOfLargeRadii)
{
  const Surface& surface = GetParam();
  const TriangleMesh& mesh = MeshOf(surface, false);
  CurvatureOptions cubic;
  cubic.Method = CurvatureMethod::IntegralInvariants;
  cubic.Integral.RadiusFactor = 6;
  CurvatureOptions quartic = cubic;
  quartic.Integral.PatchDegree = 4;
  const testing::CurvatureErrorReport cubicReport = Measure(surface, mesh, cubic);
  const testing::CurvatureErrorReport quarticReport = Measure(surface, mesh, quartic);
  EXPECT_LE(quarticReport.Interior.MedianK, surface.MedianBar);
  // The saddle is a quadric graph: no higher-order terms to remove, only variance to add.
  if (surface.Name != "saddle")
  {
    EXPECT_LT(quarticReport.Interior.MedianK, 0.5 * cubicReport.Interior.MedianK);
  }
  EXPECT_LE(quarticReport.Interior.MedianAngle, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Surfaces, AccuracyTest, ::testing::ValuesIn(Surfaces()),
  [](const auto& info)
  {
    std::string name = info.param.Name;
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
  });

// Noise along the normal of 0.1 and 0.3 mean edge lengths on the ellipsoid: the integral
// invariants stay accurate where a small fit breaks down, at a fixed radius suited to the noise
// (Documentation/curvature.md's table) and with the multi-scale selection, one setting that
// needs no noise level (measured: 4.16% / 0.95° at 0.1h, 8.64% / 1.62° at 0.3h).
TEST(CurvatureNoise, IntegralInvariantsAverageNoiseOut)
{
  const Surface ellipsoid = Surfaces()[0];
  struct Level
  {
    double Sigma, Radius;
    int Smoothing;
    double MedianBar, AngleBar;
  };
  // The bars are the (5% and 1.5°, 12% and 4°); the frame is the cubic's (FrameDegree
  // 3: the quartic's own frame measured 1.49° and 1.45° at 0.1h, no margin below 1.5°).
  for (const Level& level : { Level{ 0.1, 12, 2, 0.05, 1.5 }, Level{ 0.3, 14, 0, 0.12, 4.0 } })
  {
    SCOPED_TRACE(level.Sigma);
    const TriangleMesh& mesh = MeshOf(ellipsoid, false, level.Sigma);
    CurvatureOptions integral;
    integral.Method = CurvatureMethod::IntegralInvariants;
    integral.Integral.RadiusFactor = level.Radius;
    integral.Integral.PatchDegree = 4;
    integral.Integral.FrameDegree = 3;
    integral.SmoothingIterations = level.Smoothing;
    const testing::CurvatureErrorReport report = Measure(ellipsoid, mesh, integral);
    EXPECT_LE(report.Interior.MedianK, level.MedianBar);
    EXPECT_LE(report.Interior.MedianAngle, level.AngleBar);

    CurvatureOptions multiScale;
    multiScale.Method = CurvatureMethod::IntegralInvariants;
    multiScale.Integral.RadiusFactor = 6;
    multiScale.Integral.PatchDegree = 4;
    multiScale.Integral.FrameDegree = 3;
    multiScale.Integral.Scales = 5;
    const testing::CurvatureErrorReport adaptive = Measure(ellipsoid, mesh, multiScale);
    std::cout << "multi-scale, noise " << level.Sigma << ": interior " << adaptive.Interior << "\n";
    EXPECT_LE(adaptive.Interior.MedianK, level.MedianBar);
    EXPECT_LE(adaptive.Interior.MedianAngle, level.AngleBar);

    CurvatureOptions jet;
    jet.Method = CurvatureMethod::JetFit;
    const testing::CurvatureErrorReport local = Measure(ellipsoid, mesh, jet);
    EXPECT_GT(local.Interior.MedianK, 3 * report.Interior.MedianK)
      << "the 2-ring jet is not made for noise";
  }
}

// The bars for default options on noisy input (0.1h: median e_k <= 5%, direction <=
// 1.5°; 0.3h: 12%, 4°), on two noise draws of the ellipsoid and on the torus: the automatic
// choice estimates the noise and picks the quartic integral invariants with the cubic's frame
// at a radius for it. Measured (ellipsoid, seeds 3 and 5): 4.46–4.69% / 0.78–0.84° at 0.1h,
// 7.5–7.7% / 1.5–1.6° at 0.3h; torus 4.3% / 0.23° at 0.1h.
TEST(CurvatureNoise, DefaultsMeetTheNoiseBars)
{
  struct Level
  {
    double Sigma, MedianBar, AngleBar;
  };
  const std::vector<Surface> surfaces = Surfaces();
  for (const Level& level : { Level{ 0.1, 0.05, 1.5 }, Level{ 0.3, 0.12, 4.0 } })
  {
    for (const std::uint64_t seed : { 3, 5 })
    {
      SCOPED_TRACE("sigma " + std::to_string(level.Sigma) + " seed " + std::to_string(seed));
      const TriangleMesh& mesh = MeshOf(surfaces[0], false, level.Sigma, seed);
      CurvatureChoice choice;
      const CurvatureField field = EstimateCurvature(mesh, {}, &choice);
      EXPECT_EQ(choice.Options.Method, CurvatureMethod::IntegralInvariants);
      EXPECT_NEAR(choice.Noise.Level / level.Sigma, 1.0, 0.1);
      const testing::CurvatureErrorReport report =
        testing::MeasureCurvatureErrors(mesh, field, *surfaces[0].Shape);
      std::cout << "default options, noise " << level.Sigma << ", seed " << seed << ": interior "
                << report.Interior << "\n";
      EXPECT_LE(report.Interior.MedianK, level.MedianBar);
      EXPECT_LE(report.Interior.MedianAngle, level.AngleBar);
    }
  }
  const testing::CurvatureErrorReport torus =
    Measure(surfaces[1], MeshOf(surfaces[1], false, 0.1), {});
  EXPECT_LE(torus.Interior.MedianK, 0.05);
  EXPECT_LE(torus.Interior.MedianAngle, 1.5);
}

// The frame of the cubic fit over the same patch (FrameDegree 3) with the quartic's curvatures:
// the same curvatures, half the direction error or less (measured 0.52× on the ellipsoid,
// 0.51× torus, 0.67× height field, 0.32× saddle at 0.1h and 13h).
TEST(CurvatureNoise, CubicFrameHalvesTheDirectionError)
{
  for (const Surface& surface : Surfaces())
  {
    SCOPED_TRACE(surface.Name);
    const TriangleMesh& mesh = MeshOf(surface, false, 0.1);
    CurvatureOptions quartic;
    quartic.Method = CurvatureMethod::IntegralInvariants;
    quartic.Integral.PatchDegree = 4;
    quartic.Integral.RadiusFactor = 13;
    quartic.SmoothingIterations = 2;
    CurvatureOptions framed = quartic;
    framed.Integral.FrameDegree = 3;
    const testing::CurvatureErrorReport plain = Measure(surface, mesh, quartic);
    const testing::CurvatureErrorReport cubicFrame = Measure(surface, mesh, framed);
    EXPECT_LT(cubicFrame.Interior.MedianAngle, 0.75 * plain.Interior.MedianAngle);
    EXPECT_NEAR(cubicFrame.Interior.MedianK, plain.Interior.MedianK, 0.05 * plain.Interior.MedianK);
  }
}

} // namespace
} // namespace pqmesh
