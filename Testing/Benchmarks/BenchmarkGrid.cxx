// The integer-grid quadrangulation's speed (Filters/Core/Grid, issue 28): from a curvature field
// to the quads (the whole chain), on the default surface of `pqmesh run` meshed at edge lengths
// 0.4 and 0.2 (4,464 and 17,631 vertices; 0.2 is `pqmesh run`'s default), at spacing h 0.3.
// Stage 1 (the curvature estimate) is done once, outside the timing. Counters: quads, cones,
// flipped faces, stiffening rounds.
//
//   build/release/bin/PQMeshGridBenchmarks --benchmark_repetitions=3
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "Fields/FrameFieldTopology.h"
#include "Fields/SmoothLineField.h"
#include "Grid/CutGraph.h"
#include "Grid/IntegerGridExtraction.h"
#include "Grid/SeamlessParameterization.h"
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

const Case& Prepare(double edgeLength)
{
  static std::map<double, Case> cache;
  auto it = cache.find(edgeLength);
  if (it == cache.end())
  {
    const GeneratedMesh mesh = testing::MakeDefaultRoof()->MeshWithEdgeLength(edgeLength, 1);
    Case c;
    c.Mesh = std::make_unique<TriangleMesh>(mesh.Coordinates, mesh.Faces);
    c.Field = EstimateCurvature(*c.Mesh);
    it = cache.emplace(edgeLength, std::move(c)).first;
  }
  return it->second;
}

// The whole chain: cross field, frames and topology, cut graph, seamless map, quads.
void BM_GridQuadsDefaultSurface(benchmark::State& state)
{
  RetainFreedMemory();
  const Case& c = Prepare(static_cast<double>(state.range(0)) / 100);
  const TriangleMesh& mesh = *c.Mesh;
  SmoothLineFieldOptions crossOptions;
  crossOptions.Alignment = 0.1;
  crossOptions.Symmetry = 4;
  SeamlessParameterizationOptions mapOptions;
  mapOptions.Spacing = 0.3;
  IntegerGridMesh grid;
  FrameFieldTopology topology;
  SeamlessParameterization map;
  for (auto _ : state)
  {
    const SmoothLineFieldResult cross = ComputeSmoothLineField(mesh, c.Field.Normals,
      PrincipalDirectionGuide(c.Field, 1 / mesh.BoundingBox().diagonal().norm()), crossOptions);
    topology = ComputeFrameFieldTopology(
      mesh, FaceFramesFromCrossField(mesh, c.Field.Normals, cross.Directions));
    const CutGraph cut = ComputeCutGraph(mesh, topology);
    map = ComputeSeamlessParameterization(mesh, topology, cut, mapOptions);
    grid = ExtractIntegerGrid(mesh, cut, map);
    benchmark::DoNotOptimize(grid.NumQuads);
  }
  state.counters["vertices"] = static_cast<double>(mesh.NumVertices());
  state.counters["quads"] = static_cast<double>(grid.NumQuads);
  state.counters["cones"] = static_cast<double>(topology.Cones.size());
  state.counters["flipped"] = static_cast<double>(map.NumFlippedFaces);
  state.counters["stiffening"] = map.StiffeningRounds;
}

BENCHMARK(BM_GridQuadsDefaultSurface)
  ->Arg(40)
  ->Arg(20)
  ->ArgName("edge_cm")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

} // namespace
} // namespace pqmesh
