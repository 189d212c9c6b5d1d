// Speed of the mesh core at several sizes: adjacency, normals, the k-d tree, mesh generation,
// and reading OFF files. Figures: Documentation/mesh-core.md.
#include "AnalyticSurfaces.h"
#include "DefaultSurface.h"
#include "IO/OffReader.h"
#include "Mesh/PointIndex.h"
#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

namespace pqmesh
{
namespace
{

// Irregular torus meshes, cached per size.
const GeneratedMesh& Torus(int vertices)
{
  static std::map<int, GeneratedMesh> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
  {
    it = cache.emplace(vertices, testing::MakeTorus(2.0, 0.7)->Mesh(vertices, 3)).first;
  }
  return it->second;
}

void SetSize(benchmark::State& state, std::size_t faces)
{
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * faces));
  state.counters["faces"] = static_cast<double>(faces);
}

void BM_TriangleMesh(benchmark::State& state)
{
  const GeneratedMesh& mesh = Torus(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    TriangleMesh built(mesh.Coordinates, mesh.Faces);
    benchmark::DoNotOptimize(built.NumEdges());
  }
  SetSize(state, mesh.Faces.size());
}
BENCHMARK(BM_TriangleMesh)
  ->Arg(5000)
  ->Arg(20000)
  ->Arg(80000)
  ->Arg(320000)
  ->Unit(benchmark::kMillisecond);

void BM_VertexNormals(benchmark::State& state)
{
  const GeneratedMesh& generated = Torus(static_cast<int>(state.range(0)));
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(ComputeVertexNormals(mesh).data());
  }
  SetSize(state, generated.Faces.size());
}
BENCHMARK(BM_VertexNormals)->Arg(5000)->Arg(80000)->Arg(320000)->Unit(benchmark::kMillisecond);

void BM_PointIndexBuild(benchmark::State& state)
{
  const GeneratedMesh& mesh = Torus(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    PointIndex index(mesh.Coordinates);
    benchmark::DoNotOptimize(index.NumPoints());
  }
  SetSize(state, mesh.Faces.size());
}
BENCHMARK(BM_PointIndexBuild)->Arg(5000)->Arg(80000)->Arg(320000)->Unit(benchmark::kMillisecond);

// Radius queries of three mean edge lengths around every vertex (a typical neighbourhood).
void BM_PointIndexRadius(benchmark::State& state)
{
  const GeneratedMesh& mesh = Torus(static_cast<int>(state.range(0)));
  const PointIndex index(mesh.Coordinates);
  const double radius = 3 * testing::MeanEdgeLength(mesh);
  std::size_t found = 0;
  for (auto _ : state)
  {
    for (Eigen::Index v = 0; v < mesh.Coordinates.cols(); ++v)
    {
      found += index.WithinRadius(mesh.Coordinates.col(v), radius).size();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * mesh.Coordinates.cols()));
  state.counters["neighbours"] =
    static_cast<double>(found) / static_cast<double>(state.iterations() * mesh.Coordinates.cols());
}
BENCHMARK(BM_PointIndexRadius)->Arg(5000)->Arg(80000)->Unit(benchmark::kMillisecond);

void BM_DefaultSurface(benchmark::State& state)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(MakeDefaultSurface().Faces.size());
  }
}
BENCHMARK(BM_DefaultSurface)->Unit(benchmark::kMillisecond);

void BM_ReadOff(benchmark::State& state)
{
  const std::string path = std::string(PQMESH_SHARED_DIR) + "/data/Concerthall.off";
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError("no shared data");
    return;
  }
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(ReadOff(path).NumPolygons());
  }
  state.SetBytesProcessed(
    static_cast<std::int64_t>(state.iterations() * std::filesystem::file_size(path)));
}
BENCHMARK(BM_ReadOff)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace pqmesh
