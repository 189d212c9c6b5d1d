// Stages 4 and 5's speed: a whole network of curvature lines (both families, the fill pass
// included) on the default surface (the `pqmesh run` mesh, 0.2 m edges) and on an irregular
// 100k-triangle height field; the tensor field and the umbilics are computed once, outside the
// timing. The tracing is sequential: the thread count only affects the setup and the coverage
// figure. The quad extraction of each network (sequential).
//
//   build/release/bin/PQMeshLineBenchmarks --benchmark_repetitions=5
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "DefaultSurface.h"
#include "Lines/CurvatureLineTracing.h"
#include "Quads/QuadExtraction.h"
#include "Support/Parallel.h"
#include "Umbilics/UmbilicDetection.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace pqmesh
{
namespace
{

struct Case
{
  std::unique_ptr<TriangleMesh> Mesh;
  CurvatureField Field;
  std::vector<Umbilic> Umbilics;
};

const Case& Prepare(int which)
{
  static std::map<int, Case> cache;
  auto it = cache.find(which);
  if (it == cache.end())
  {
    const GeneratedMesh mesh =
      which == 0 ? MakeDefaultSurface() : testing::MakeTwoBumps()->Mesh(50000, 3);
    Case c;
    c.Mesh = std::make_unique<TriangleMesh>(mesh.Coordinates, mesh.Faces);
    c.Field = EstimateCurvature(*c.Mesh);
    const PrincipalFieldView view{ c.Field.Normals, c.Field.Curvatures, c.Field.Directions1,
      c.Field.Directions2, c.Field.Valid };
    c.Umbilics = DetectUmbilics(*c.Mesh, view).Umbilics;
    it = cache.emplace(which, std::move(c)).first;
  }
  return it->second;
}

void Run(benchmark::State& state, LineIntegration integration)
{
  const Case& c = Prepare(static_cast<int>(state.range(0)));
  SetThreadCount(static_cast<int>(state.range(1)));
  LineTracingOptions options;
  options.Integration = integration;
  const PrincipalFieldView view{ c.Field.Normals, c.Field.Curvatures, c.Field.Directions1,
    c.Field.Directions2, c.Field.Valid };
  LineTracingResult result;
  for (auto _ : state)
  {
    result = TraceCurvatureLines(*c.Mesh, view, view, c.Umbilics, options);
    benchmark::DoNotOptimize(result.Lines.data());
  }
  SetThreadCount(0);
  std::size_t points = 0;
  for (const TracedLine& line : result.Lines)
  {
    points += line.Points.size();
  }
  state.counters["faces"] = c.Mesh->NumFaces();
  state.counters["family1"] = static_cast<double>(result.NumLines[0]);
  state.counters["family2"] = static_cast<double>(result.NumLines[1]);
  state.counters["points"] = static_cast<double>(points);
  state.counters["uncovered%"] =
    100 * std::max(result.UncoveredFraction[0], result.UncoveredFraction[1]);
}

void BM_LinesRungeKutta(benchmark::State& state)
{
  Run(state, LineIntegration::RungeKutta);
}

void BM_LinesFaceSegments(benchmark::State& state)
{
  Run(state, LineIntegration::FaceSegments);
}

// Surface 0: the default surface; 1: the two-bumps height field, 100k triangles.
void Cases(benchmark::internal::Benchmark* b)
{
  for (const int surface : { 0, 1 })
  {
    for (const int threads : { 1, 2 })
    {
      b->Args({ surface, threads });
    }
  }
  b->ArgNames({ "surface", "threads" })->Unit(benchmark::kMillisecond)->UseRealTime();
}

// Stage 5 on stage 4's default network of each surface (traced once, outside the timing).
void BM_QuadExtraction(benchmark::State& state)
{
  const Case& c = Prepare(static_cast<int>(state.range(0)));
  static std::map<int, LineTracingResult> networks;
  auto it = networks.find(static_cast<int>(state.range(0)));
  if (it == networks.end())
  {
    const PrincipalFieldView view{ c.Field.Normals, c.Field.Curvatures, c.Field.Directions1,
      c.Field.Directions2, c.Field.Valid };
    it = networks
           .emplace(
             static_cast<int>(state.range(0)), TraceCurvatureLines(*c.Mesh, view, view, c.Umbilics))
           .first;
  }
  QuadExtractionResult result;
  for (auto _ : state)
  {
    result = ExtractQuadMesh(*c.Mesh, it->second.Lines, c.Umbilics);
    benchmark::DoNotOptimize(result.Mesh.Coordinates.data());
  }
  state.counters["lines"] = static_cast<double>(it->second.Lines.size());
  state.counters["quadFaces"] = static_cast<double>(result.Mesh.NumPolygons());
  state.counters["quads%"] = 100 * result.Quality.QuadFraction;
}

// Stage 5 on the analytic surfaces of TestQuadExtraction.cxx (irregular meshes, jet-fitted
// curvature, default network), with the figures of quads.md as counters.
void BM_QuadExtractionAnalytic(benchmark::State& state)
{
  struct Network
  {
    std::unique_ptr<TriangleMesh> Mesh;
    std::vector<Umbilic> Umbilics;
    LineTracingResult Lines;
  };
  static std::map<int, Network> cache;
  const int which = static_cast<int>(state.range(0));
  auto it = cache.find(which);
  if (it == cache.end())
  {
    const std::unique_ptr<testing::AnalyticSurface> surface =
      which == 0   ? testing::MakeTorus(4, 1)
      : which == 1 ? testing::MakeCylinder(1, 4)
      : which == 2 ? testing::MakeSaddle(1, 1)
      : which == 3 ? testing::MakeEllipsoid(3, 2, 1)
                   : testing::MakeDefaultRoof();
    const GeneratedMesh generated =
      surface->Mesh(which == 0 || which == 3 ? 30000 : 20000, which == 0 ? 5 : 3);
    Network n;
    n.Mesh = std::make_unique<TriangleMesh>(generated.Coordinates, generated.Faces);
    const CurvatureField field = EstimateCurvature(*n.Mesh);
    const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
      field.Directions2, field.Valid };
    n.Umbilics = DetectUmbilics(*n.Mesh, view).Umbilics;
    n.Lines = TraceCurvatureLines(*n.Mesh, view, view, n.Umbilics);
    it = cache.emplace(which, std::move(n)).first;
  }
  QuadExtractionResult result;
  for (auto _ : state)
  {
    result = ExtractQuadMesh(*it->second.Mesh, it->second.Lines.Lines, it->second.Umbilics);
    benchmark::DoNotOptimize(result.Mesh.Coordinates.data());
  }
  state.counters["faces"] = static_cast<double>(result.Mesh.NumPolygons());
  state.counters["quads%"] = 100 * result.Quality.QuadFraction;
  state.counters["areaRatio"] = result.AreaRatio();
  state.counters["topologyOK"] = result.TopologyMatches() ? 1 : 0;
  state.counters["minAngle"] = result.MinimumCrossingAngle;
  state.counters["meanPlanarity"] = result.Quality.MeanPlanarity;
}

BENCHMARK(BM_LinesRungeKutta)->Apply(Cases);
BENCHMARK(BM_LinesFaceSegments)->Apply(Cases);
// Surface 0 torus, 1 cylinder, 2 saddle, 3 ellipsoid, 4 the default surface's analytic roof.
BENCHMARK(BM_QuadExtractionAnalytic)
  ->DenseRange(0, 4)
  ->ArgName("surface")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_QuadExtraction)
  ->Arg(0)
  ->Arg(1)
  ->ArgName("surface")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

} // namespace
} // namespace pqmesh
