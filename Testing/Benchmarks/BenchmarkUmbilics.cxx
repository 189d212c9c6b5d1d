// Stage 3's speed: umbilic detection on irregular ellipsoid meshes (the tensor field is
// estimated once per size, outside the timing), both detection methods, 1 and 2 threads.
//
//   build/release/bin/PQMeshUmbilicBenchmarks --benchmark_repetitions=5
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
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
};

// An irregular ellipsoid (3, 2, 1) and its jet-fit curvature, built once per size.
const Case& Ellipsoid(int vertices)
{
  static std::map<int, Case> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
  {
    const GeneratedMesh mesh = testing::MakeEllipsoid(3, 2, 1)->Mesh(vertices, 3);
    Case c;
    c.Mesh = std::make_unique<TriangleMesh>(mesh.Coordinates, mesh.Faces);
    c.Field = EstimateCurvature(*c.Mesh);
    it = cache.emplace(vertices, std::move(c)).first;
  }
  return it->second;
}

void Run(benchmark::State& state, UmbilicDetection detection)
{
  const Case& c = Ellipsoid(static_cast<int>(state.range(0)));
  SetThreadCount(static_cast<int>(state.range(1)));
  UmbilicOptions options;
  options.Detection = detection;
  const PrincipalFieldView view{ c.Field.Normals, c.Field.Curvatures, c.Field.Directions1,
    c.Field.Directions2, c.Field.Valid };
  std::size_t found = 0;
  for (auto _ : state)
  {
    const UmbilicResult result = DetectUmbilics(*c.Mesh, view, options);
    found = result.Umbilics.size();
    benchmark::DoNotOptimize(result.IndexSum);
  }
  SetThreadCount(0);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * c.Mesh->NumFaces());
  state.counters["faces"] = c.Mesh->NumFaces();
  state.counters["umbilics"] = static_cast<double>(found);
}

void BM_UmbilicsLineFieldIndex(benchmark::State& state)
{
  Run(state, UmbilicDetection::LineFieldIndex);
}

void BM_UmbilicsBarycentricSolve(benchmark::State& state)
{
  Run(state, UmbilicDetection::BarycentricSolve);
}

// 500,000 vertices: about a million faces, the bar (under 0.3 s).
void Sizes(benchmark::internal::Benchmark* b)
{
  for (const int vertices : { 10000, 100000, 500000 })
  {
    for (const int threads : { 1, 2 })
    {
      b->Args({ vertices, threads });
    }
  }
  b->ArgNames({ "vertices", "threads" })->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_UmbilicsLineFieldIndex)->Apply(Sizes);
BENCHMARK(BM_UmbilicsBarycentricSolve)->Apply(Sizes);

} // namespace
} // namespace pqmesh
