// The global line fields' speed (SmoothLineField.h): the smoothest field (the eigenproblem:
// Spectra's shift-invert Lanczos on CHOLMOD's Cholesky) and the field aligned to the principal
// directions (one sparse Cholesky solve) on irregular ellipsoids of 10k to 100k vertices; the
// mesh and its exact tensor field are made once, outside the timing. Counters: Spectra's
// restarts and the singularities. And the spectral conformal parameterization
// (ConformalParameterization.h, the other eigenproblem of issue 12) of the default roof.
//
//   build/release/bin/PQMeshLineFieldBenchmarks --benchmark_repetitions=3
#include "AnalyticSurfaces.h"
#include "ConformalParameterization.h"
#include "CurvatureErrors.h"
#include "ProcessMemory.h"
#include "SmoothLineField.h"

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
  CurvatureField Field{ 0 };
};

const Case& Prepare(int vertices)
{
  static std::map<int, Case> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
  {
    const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
    const GeneratedMesh mesh = ellipsoid->Mesh(vertices, 7);
    Case c;
    c.Mesh = std::make_unique<TriangleMesh>(mesh.Coordinates, mesh.Faces);
    c.Field = testing::TruthField(*ellipsoid, *c.Mesh);
    it = cache.emplace(vertices, std::move(c)).first;
  }
  return it->second;
}

void BM_SmoothestLineField(benchmark::State& state)
{
  RetainFreedMemory(); // as pqmesh does: CHOLMOD's workspaces are not mapped afresh each time
  const Case& c = Prepare(static_cast<int>(state.range(0)));
  SmoothLineFieldResult result;
  for (auto _ : state)
  {
    result = ComputeSmoothLineField(*c.Mesh, c.Field.Normals);
    benchmark::DoNotOptimize(result.Energy);
  }
  state.counters["restarts"] = result.Iterations;
  state.counters["singularities"] = static_cast<double>(result.SingularFaces.size());
}

void BM_AlignedLineField(benchmark::State& state)
{
  RetainFreedMemory();
  const Case& c = Prepare(static_cast<int>(state.range(0)));
  const LineFieldGuide guide = PrincipalDirectionGuide(c.Field);
  SmoothLineFieldOptions options;
  options.Alignment = 10;
  SmoothLineFieldResult result;
  for (auto _ : state)
  {
    result = ComputeSmoothLineField(*c.Mesh, c.Field.Normals, guide, options);
    benchmark::DoNotOptimize(result.Energy);
  }
  state.counters["singularities"] = static_cast<double>(result.SingularFaces.size());
}

BENCHMARK(BM_SmoothestLineField)
  ->ArgName("vertices")
  ->Arg(10000)
  ->Arg(100000)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignedLineField)
  ->ArgName("vertices")
  ->Arg(10000)
  ->Arg(100000)
  ->Unit(benchmark::kMillisecond);

void BM_ConformalParameterization(benchmark::State& state)
{
  RetainFreedMemory();
  static std::map<int, std::unique_ptr<TriangleMesh>> cache;
  const int vertices = static_cast<int>(state.range(0));
  std::unique_ptr<TriangleMesh>& mesh = cache[vertices];
  if (!mesh)
  {
    const GeneratedMesh generated = testing::MakeDefaultRoof()->Mesh(vertices, 7);
    mesh = std::make_unique<TriangleMesh>(generated.Coordinates, generated.Faces);
  }
  ConformalParameterizationResult result;
  for (auto _ : state)
  {
    result = ComputeConformalParameterization(*mesh);
    benchmark::DoNotOptimize(result.Eigenvalue);
  }
  state.counters["restarts"] = result.Iterations;
  state.counters["meanAngleDistortion"] = result.MeanAngleDistortion;
}

BENCHMARK(BM_ConformalParameterization)
  ->ArgName("vertices")
  ->Arg(10000)
  ->Arg(100000)
  ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace pqmesh
