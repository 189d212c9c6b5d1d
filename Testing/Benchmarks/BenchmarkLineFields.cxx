// The global line fields' speed (SmoothLineField.h): the smoothest field (the eigenproblem:
// Spectra's shift-invert Lanczos on CHOLMOD's Cholesky) and the field aligned to the principal
// directions (one sparse Cholesky solve) on irregular ellipsoids of 10k to 100k vertices; the
// mesh and its exact tensor field are made once, outside the timing. Counters: Spectra's
// restarts and the singularities. And the spectral conformal parameterization
// (ConformalParameterization.h, the other eigenproblem of Documentation/fields.md) of the default roof, and
// tracing 100 lines in its parameter domain (ParameterSpaceTracing.h; the map made once).
//
//   build/release/bin/PQMeshLineFieldBenchmarks --benchmark_repetitions=3
#include "AnalyticSurfaces.h"
#include "CurvatureErrors.h"
#include "Fields/ConformalParameterization.h"
#include "Fields/SmoothLineField.h"
#include "Lines/ParameterSpaceTracing.h"
#include "Support/ProcessMemory.h"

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

/// The default roof meshed with `vertices` vertices, its exact field and its conformal map, made
/// once per size (outside the timed loops).
struct RoofCase
{
  std::unique_ptr<TriangleMesh> Mesh;
  CurvatureField Field;
  Eigen::Matrix2Xd Map;
};

const RoofCase& Roof(int vertices)
{
  static std::map<int, RoofCase> cases;
  RoofCase& c = cases[vertices];
  if (!c.Mesh)
  {
    const auto roof = testing::MakeDefaultRoof();
    const GeneratedMesh generated = roof->Mesh(vertices, 7);
    c.Mesh = std::make_unique<TriangleMesh>(generated.Coordinates, generated.Faces);
    c.Field = testing::TruthField(*roof, *c.Mesh);
    c.Map = ComputeConformalParameterization(*c.Mesh).Coordinates;
  }
  return c;
}

void BM_ParameterSpaceTracing(benchmark::State& state)
{
  const RoofCase& roof = Roof(static_cast<int>(state.range(0)));
  const TriangleMesh* mesh = roof.Mesh.get();
  const CurvatureField& field = roof.Field;
  const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
    field.Directions2, field.Valid };
  // 50 seeds on a line across the roof, both families.
  std::vector<UserSeed> seeds;
  const Eigen::AlignedBox3d box = mesh->BoundingBox();
  for (int i = 0; i < 50; ++i)
  {
    const double t = (i + 0.5) / 50;
    seeds.push_back({ box.min() + t * (box.max() - box.min()), 0 });
  }
  std::vector<ParameterSpaceLine> lines;
  for (auto _ : state)
  {
    lines = TraceInParameterSpace(*mesh, roof.Map, view, seeds);
    benchmark::DoNotOptimize(lines.data());
  }
  double steps = 0, points = 0;
  for (const ParameterSpaceLine& line : lines)
  {
    steps += static_cast<double>(line.NumSteps);
    points += static_cast<double>(line.Points.size());
  }
  state.counters["lines"] = static_cast<double>(lines.size());
  state.counters["steps"] = steps;
  state.counters["points"] = points;
}

/// The whole network (seeding, spacing, stopping, coverage) of the default roof's exact field,
/// on the mesh (domain 0) or in the conformal plane (domain 1, the map included).
void BM_LineNetwork(benchmark::State& state)
{
  const RoofCase& roof = Roof(static_cast<int>(state.range(0)));
  const TriangleMesh* mesh = roof.Mesh.get();
  const CurvatureField& field = roof.Field;
  const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
    field.Directions2, field.Valid };
  LineTracingOptions options;
  options.Domain = state.range(1) == 1 ? Domain::Conformal : Domain::Surface;
  LineTracingResult result;
  for (auto _ : state)
  {
    result = TraceCurvatureLines(*mesh, view, view, {}, options);
    benchmark::DoNotOptimize(result.Lines.data());
  }
  state.counters["lines"] = static_cast<double>(result.Lines.size());
  state.counters["steps"] = static_cast<double>(result.NumSteps);
}

BENCHMARK(BM_LineNetwork)
  ->ArgNames({ "vertices", "conformal" })
  ->Args({ 20000, 0 })
  ->Args({ 20000, 1 })
  ->Args({ 100000, 0 })
  ->Args({ 100000, 1 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParameterSpaceTracing)
  ->ArgName("vertices")
  ->Arg(20000)
  ->Arg(100000)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConformalParameterization)
  ->ArgName("vertices")
  ->Arg(10000)
  ->Arg(100000)
  ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace pqmesh
