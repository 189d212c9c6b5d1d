// Stage 6: PQ perturbation to tolerance (max Planarity 1e-3), both solvers side by side.
//   build/release/bin/PQMeshPlanarizationBenchmarks --benchmark_repetitions=3
// BM_PlanarizeNet: a translational net of N quads with noise of 1% of an edge, near an
// irregular mesh of its surface. BM_PlanarizeStageFive: stage 5's mesh of the default surface's
// analytic roof (20k-vertex irregular mesh, default network), n-gons kept (0) or split (1).
// Freed memory is kept for reuse, as the pqmesh command line does (ProcessMemory.h).
#include "Curvature/CurvatureEstimation.h"
#include "LineReport.h"
#include "Planarization/Planarization.h"
#include "Quads/QuadExtraction.h"
#include "Support/ProcessMemory.h"
#include "TranslationalNets.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

namespace pqmesh
{
namespace
{

void Report(benchmark::State& state, const PlanarizationResult& r)
{
  state.counters["faces"] = static_cast<double>(r.Mesh.NumPolygons());
  state.counters["iterations"] = r.Iterations;
  state.counters["converged"] = r.Converged ? 1 : 0;
  state.counters["maxPlanarity"] = r.Quality.MaxPlanarity;
  state.counters["maxAngleDefect"] = r.Quality.MaxAbsAngleDefect;
  state.counters["closeMean%"] = 100 * r.MeanCloseness() / r.ReferenceDiagonal;
  state.counters["closeMax%"] = 100 * r.MaxCloseness() / r.ReferenceDiagonal;
}

PlanarizationOptions OptionsFor(benchmark::State& state, int solverArgument)
{
  PlanarizationOptions options;
  options.Solver =
    state.range(solverArgument) == 0 ? PlanarizationSolver::SQP : PlanarizationSolver::Penalty;
  return options;
}

void BM_PlanarizeNet(benchmark::State& state)
{
  RetainFreedMemory();
  struct Case
  {
    PolygonMesh Net;
    std::unique_ptr<TriangleMesh> Reference;
  };
  static std::map<int, Case> cache;
  const int quads = static_cast<int>(state.range(0));
  auto it = cache.find(quads);
  if (it == cache.end())
  {
    const int side = static_cast<int>(std::lround(std::sqrt(quads))) + 1;
    Case c;
    c.Net = testing::TranslationalNet(side, side, 3);
    testing::AddCoordinateNoise(c.Net, 0.01 * 2.0 / (side - 1), 11);
    c.Reference = std::make_unique<TriangleMesh>(testing::TranslationalReference(quads));
    it = cache.emplace(quads, std::move(c)).first;
  }
  const PlanarizationOptions options = OptionsFor(state, 1);
  PlanarizationResult result;
  for (auto _ : state)
  {
    result = PlanarizeMesh(it->second.Net, *it->second.Reference, {}, options);
    benchmark::DoNotOptimize(result.Mesh.Coordinates.data());
  }
  Report(state, result);
}

void BM_PlanarizeStageFive(benchmark::State& state)
{
  RetainFreedMemory();
  struct Case
  {
    std::unique_ptr<TriangleMesh> Mesh;
    QuadExtractionResult Quads;
  };
  static std::map<int, Case> cache;
  const int split = static_cast<int>(state.range(0));
  auto it = cache.find(split);
  if (it == cache.end())
  {
    const GeneratedMesh generated = testing::MakeDefaultRoof()->Mesh(20000, 3);
    Case c;
    c.Mesh = std::make_unique<TriangleMesh>(generated.Coordinates, generated.Faces);
    std::vector<Umbilic> umbilics;
    const LineTracingResult lines =
      testing::Trace(*c.Mesh, EstimateCurvature(*c.Mesh), {}, {}, &umbilics);
    QuadExtractionOptions extraction;
    extraction.SplitPolygons = split != 0;
    c.Quads = ExtractQuadMesh(*c.Mesh, lines.Lines, umbilics, extraction);
    it = cache.emplace(split, std::move(c)).first;
  }
  const PlanarizationOptions options = OptionsFor(state, 1);
  PlanarizationResult result;
  for (auto _ : state)
  {
    result =
      PlanarizeMesh(it->second.Quads.Mesh, *it->second.Mesh, it->second.Quads.Lines, options);
    benchmark::DoNotOptimize(result.Mesh.Coordinates.data());
  }
  Report(state, result);
}

BENCHMARK(BM_PlanarizeNet)
  ->ArgsProduct({ { 10000, 100000 }, { 0, 1 } })
  ->ArgNames({ "quads", "penalty" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);
BENCHMARK(BM_PlanarizeStageFive)
  ->ArgsProduct({ { 0, 1 }, { 0, 1 } })
  ->ArgNames({ "split", "penalty" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

} // namespace
} // namespace pqmesh
