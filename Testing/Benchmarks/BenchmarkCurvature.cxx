// Speed of the curvature estimators and of the relative curvature tensor at several mesh sizes
// (items: vertices). Figures: Documentation/curvature.md and relative.md. The second argument
// is the thread count (0: all).
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"
#include "Relative/MeshRelativeSphere.h"
#include "Relative/NormalMatching.h"
#include "Relative/RelativeCurvature.h"
#include "Relative/SphericalHarmonics.h"
#include "Support/Parallel.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

namespace pqmesh
{
namespace
{

// Irregular torus meshes, built once per size.
const TriangleMesh& Torus(int vertices)
{
  static std::map<int, std::unique_ptr<TriangleMesh>> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
  {
    const GeneratedMesh mesh = testing::MakeTorus(2.0, 0.75)->Mesh(vertices, 3);
    it =
      cache.emplace(vertices, std::make_unique<TriangleMesh>(mesh.Coordinates, mesh.Faces)).first;
  }
  return *it->second;
}

// The size of the thesis' table 6.1 mesh, 4845 vertices and 9408 faces: a 57 × 85 grid, here
// on the height field z = 0.3 sin x cos y over [−2, 2] × [−3, 3].
const TriangleMesh& ThesisGrid()
{
  static const TriangleMesh grid = []
  {
    const int nx = 57, ny = 85;
    Points points(3, nx * ny);
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const double x = -2 + 4.0 * i / (nx - 1), y = -3 + 6.0 * j / (ny - 1);
        points.col(j * nx + i) << x, y, 0.3 * std::sin(x) * std::cos(y);
      }
    }
    std::vector<Face> faces;
    for (int j = 0; j + 1 < ny; ++j)
    {
      for (int i = 0; i + 1 < nx; ++i)
      {
        const Index a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
        faces.push_back({ a, b, d });
        faces.push_back({ a, d, c });
      }
    }
    return TriangleMesh(points, faces);
  }();
  return grid;
}

// `surface` with normal noise of 0.1 mean edge lengths (the accuracy tests' noise), made once
// per size.
const TriangleMesh& Noisy(const testing::AnalyticSurface& surface, int vertices,
  std::uint64_t meshSeed, std::uint64_t noiseSeed,
  std::map<int, std::unique_ptr<TriangleMesh>>& cache)
{
  auto it = cache.find(vertices);
  if (it == cache.end())
  {
    GeneratedMesh mesh = surface.Mesh(vertices, meshSeed);
    testing::AddNormalNoise(mesh, surface, 0.1, noiseSeed);
    it =
      cache.emplace(vertices, std::make_unique<TriangleMesh>(mesh.Coordinates, mesh.Faces)).first;
  }
  return *it->second;
}

const TriangleMesh& NoisyTorus(int vertices)
{
  static std::map<int, std::unique_ptr<TriangleMesh>> cache;
  return Noisy(*testing::MakeTorus(2.0, 0.75), vertices, 3, 4, cache);
}

// The ellipsoid 3, 2, 1 (issue 30's surface).
const TriangleMesh& NoisyEllipsoid(int vertices)
{
  static std::map<int, std::unique_ptr<TriangleMesh>> cache;
  return Noisy(*testing::MakeEllipsoid(3, 2, 1), vertices, 7, 3, cache);
}

void RunEstimatorOn(
  benchmark::State& state, const TriangleMesh& mesh, const CurvatureOptions& options)
{
  SetThreadCount(static_cast<int>(state.range(1)));
  for (auto _ : state)
  {
    const CurvatureField field = EstimateCurvature(mesh, options);
    benchmark::DoNotOptimize(field.Curvatures.data());
  }
  SetThreadCount(0);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * mesh.NumVertices());
  state.counters["vertices"] = mesh.NumVertices();
}

void RunEstimator(benchmark::State& state, const CurvatureOptions& options)
{
  RunEstimatorOn(state, Torus(static_cast<int>(state.range(0))), options);
}

CurvatureOptions Method(CurvatureMethod method)
{
  CurvatureOptions options;
  options.Method = method;
  return options;
}

void BM_JetFit(benchmark::State& state)
{
  RunEstimator(state, Method(CurvatureMethod::JetFit));
}

void BM_FaceTensors(benchmark::State& state)
{
  RunEstimator(state, Method(CurvatureMethod::FaceTensors));
}

// At the default radius (IntegralInvariantOptions::RadiusFactor mean edge lengths).
void BM_IntegralInvariantsPatch(benchmark::State& state)
{
  RunEstimator(state, Method(CurvatureMethod::IntegralInvariants));
}

// The setting Documentation/curvature.md recommends for noise of 0.1 mean edge lengths.
void BM_IntegralInvariantsForNoise(benchmark::State& state)
{
  CurvatureOptions options = Method(CurvatureMethod::IntegralInvariants);
  options.Integral.RadiusFactor = 12;
  options.Integral.PatchDegree = 4;
  options.SmoothingIterations = 2;
  RunEstimator(state, options);
}

// The default (Automatic) on the clean torus (the jet plus the noise estimate) and on the noisy
// one (the noise estimate, the radius check and the quartic integral invariants it chooses).
void BM_AutomaticClean(benchmark::State& state)
{
  RunEstimator(state, {});
}

void BM_AutomaticNoisy(benchmark::State& state)
{
  RunEstimatorOn(state, NoisyTorus(static_cast<int>(state.range(0))), {});
}

// Multi-scale with the cubic frame: 5 radii from 6 mean edge lengths.
CurvatureOptions MultiScale()
{
  CurvatureOptions options = Method(CurvatureMethod::IntegralInvariants);
  options.Integral.RadiusFactor = 6;
  options.Integral.PatchDegree = 4;
  options.Integral.FrameDegree = 3;
  options.Integral.Scales = 5;
  return options;
}

// On the noisy torus.
void BM_MultiScaleForNoise(benchmark::State& state)
{
  RunEstimatorOn(state, NoisyTorus(static_cast<int>(state.range(0))), MultiScale());
}

// On the noisy ellipsoid, whose radii of curvature (1/3 to 4.5) stop fewer radii.
void BM_MultiScaleForNoiseEllipsoid(benchmark::State& state)
{
  RunEstimatorOn(state, NoisyEllipsoid(static_cast<int>(state.range(0))), MultiScale());
}

// The noise estimate alone (2,000 cubic fits).
void BM_NoiseEstimate(benchmark::State& state)
{
  const TriangleMesh& mesh = Torus(static_cast<int>(state.range(0)));
  const Points normals = ComputeVertexNormals(mesh);
  SetThreadCount(static_cast<int>(state.range(1)));
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(EstimateNoise(mesh, normals).Sigma);
  }
  SetThreadCount(0);
  state.counters["vertices"] = mesh.NumVertices();
}

void BM_IntegralInvariantsBall(benchmark::State& state)
{
  CurvatureOptions options = Method(CurvatureMethod::IntegralInvariants);
  options.Integral.Domain = IntegralInvariantDomain::Ball;
  RunEstimator(state, options);
}

// Sizes (20k to 1M vertices) on all threads, and 20k / 1M on one thread.
void Sizes(benchmark::internal::Benchmark* b)
{
  for (int vertices : { 20000, 80000, 320000, 1000000 })
  {
    b->Args({ vertices, 0 });
  }
  b->Args({ 20000, 1 });
  b->Args({ 1000000, 1 });
  b->ArgNames({ "vertices", "threads" });
  b->Unit(benchmark::kMillisecond);
  b->UseRealTime();
}

BENCHMARK(BM_JetFit)->Apply(Sizes);
BENCHMARK(BM_FaceTensors)->Apply(Sizes);
BENCHMARK(BM_IntegralInvariantsPatch)->Apply(Sizes);
BENCHMARK(BM_IntegralInvariantsBall)->Apply(Sizes);
BENCHMARK(BM_NoiseEstimate)->Apply(Sizes);
BENCHMARK(BM_AutomaticClean)->Apply(Sizes);
BENCHMARK(BM_AutomaticNoisy)
  ->Args({ 20000, 0 })
  ->Args({ 80000, 0 })
  ->ArgNames({ "vertices", "threads" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_MultiScaleForNoise)
  ->Args({ 20000, 0 })
  ->ArgNames({ "vertices", "threads" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_MultiScaleForNoiseEllipsoid)
  ->Args({ 20000, 0 })
  ->ArgNames({ "vertices", "threads" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_IntegralInvariantsForNoise)
  ->Args({ 20000, 0 })
  ->Args({ 80000, 0 })
  ->ArgNames({ "vertices", "threads" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// The relative tensor's update when only R changes (stage 1 done once): the superellipsoid of
// the thesis' architectural example, rotated, is the costliest analytic R (powers per normal).
void BM_RelativeCurvatureSuperellipsoid(benchmark::State& state)
{
  const TriangleMesh& mesh = Torus(static_cast<int>(state.range(0)));
  const CurvatureField field = EstimateCurvature(mesh, Method(CurvatureMethod::FaceTensors));
  auto sphere = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  sphere->SetRotation(RotationFromDegrees(10, 20, 30));
  SetThreadCount(static_cast<int>(state.range(1)));
  for (auto _ : state)
  {
    const RelativeCurvatureField relative = ComputeRelativeCurvature(field, *sphere);
    benchmark::DoNotOptimize(relative.Curvatures.data());
  }
  SetThreadCount(0);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * mesh.NumVertices());
  state.counters["vertices"] = mesh.NumVertices();
}

BENCHMARK(BM_RelativeCurvatureSuperellipsoid)
  ->Args({ 4845, 0 })
  ->Args({ 4845, 1 })
  ->Args({ 1000000, 0 })
  ->ArgNames({ "vertices", "threads" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Thesis table 6.1: the update of the relative tensor when R, a spherical-harmonic support
// function of the given degree, changes (its construction, the rotation of its coefficients
// into the pole frame, included).
void BM_RelativeCurvatureSphericalHarmonics(benchmark::State& state)
{
  const TriangleMesh& mesh =
    state.range(0) == 4845 ? ThesisGrid() : Torus(static_cast<int>(state.range(0)));
  const CurvatureField field = EstimateCurvature(mesh, Method(CurvatureMethod::FaceTensors));
  const int degree = static_cast<int>(state.range(1));
  const SphericalHarmonicCoefficients coefficients =
    FitSphericalHarmonics(*RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5), degree);
  for (auto _ : state)
  {
    const auto sphere = RelativeSphere::SphericalHarmonics(coefficients);
    const RelativeCurvatureField relative = ComputeRelativeCurvature(field, *sphere);
    benchmark::DoNotOptimize(relative.Curvatures.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * mesh.NumVertices());
  state.counters["vertices"] = mesh.NumVertices();
}

BENCHMARK(BM_RelativeCurvatureSphericalHarmonics)
  ->ArgsProduct({ { 4845 }, { 5, 10, 20, 30, 40, 50, 60 } })
  ->Args({ 1000000, 20 })
  ->ArgNames({ "vertices", "degree" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Thesis table 6.1, mesh rows: the update when R is a convex mesh that is rotated (R's
// curvature, estimated once, is not part of the update, as in the thesis).
void BM_RelativeCurvatureMesh(benchmark::State& state)
{
  const TriangleMesh& mesh = ThesisGrid();
  const CurvatureField field = EstimateCurvature(mesh, Method(CurvatureMethod::FaceTensors));
  const GeneratedMesh generated =
    testing::MakeEllipsoid(2, 0.7, 1.4)->Mesh(static_cast<int>(state.range(0)), 5);
  const std::shared_ptr<const RelativeSphere> base =
    MakeMeshRelativeSphere(TriangleMesh(generated.Coordinates, generated.Faces));
  double angle = 0;
  for (auto _ : state)
  {
    auto sphere = RelativeSphere::Sharing(base);
    sphere->SetRotation(RotationFromDegrees(0, 0, angle += 1));
    const RelativeCurvatureField relative = ComputeRelativeCurvature(field, *sphere);
    benchmark::DoNotOptimize(relative.Curvatures.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * mesh.NumVertices());
  state.counters["vertices"] = mesh.NumVertices();
  state.counters["sphere_vertices"] = static_cast<double>(generated.Coordinates.cols());
}

BENCHMARK(BM_RelativeCurvatureMesh)
  ->Arg(2039)
  ->Arg(4487)
  ->Arg(16004)
  ->ArgName("sphere")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Matching the thesis grid's normals to R's vertices: the walks of algorithms 6.1/6.2 (0) and
// the k-d tree (1), R the ellipsoid (2, 0.7, 1.4) with evenly spread normals (where the walk
// is exact) at 2,562 / 10,242 / 40,962 vertices.
void BM_NormalMatching(benchmark::State& state)
{
  const TriangleMesh& mesh = ThesisGrid();
  const Points normals = EstimateCurvature(mesh, Method(CurvatureMethod::FaceTensors)).Normals;
  const RelativeSphereSurface even = TessellateRelativeSphere(
    *RelativeSphere::Ellipsoid(2, 0.7, 1.4), static_cast<int>(state.range(0)));
  const TriangleMesh sphere(even.Coordinates, even.Faces);
  const PointIndex index(even.Normals);
  for (auto _ : state)
  {
    const std::vector<Index> matches = state.range(1) == 0
                                         ? MatchNormalsByWalk(mesh, normals, sphere, even.Normals)
                                         : MatchNormalsByIndex(normals, index);
    benchmark::DoNotOptimize(matches.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * mesh.NumVertices());
  state.counters["sphere_vertices"] = sphere.NumVertices();
}

BENCHMARK(BM_NormalMatching)
  ->ArgsProduct({ { 4, 5, 6 }, { 0, 1 } })
  ->ArgNames({ "subdivisions", "index" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

} // namespace
} // namespace pqmesh
