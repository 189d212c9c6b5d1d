// The VTK layer: vtkPQMeshValidator (conversion, validation, adjacency, normals, field data)
// beside vtkPolyDataNormals (normals with consistent orientation) on the same meshes, and
// reading the shared data files. Figures: Documentation/mesh-core.md.
#include "AnalyticSurfaces.h"
#include "VTKFixtures.h"

#include "vtkPQMeshReader.h"
#include "vtkPQMeshValidator.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

namespace pqmesh
{
namespace
{

vtkPolyData* Torus(int vertices)
{
  static std::map<int, vtkSmartPointer<vtkPolyData>> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
  {
    it =
      cache.emplace(vertices, testing::ToPolyData(testing::MakeTorus(2.0, 0.7)->Mesh(vertices, 3)))
        .first;
  }
  return it->second;
}

void BM_vtkPQMeshValidator(benchmark::State& state)
{
  vtkPolyData* mesh = Torus(static_cast<int>(state.range(0)));
  vtkNew<vtkPQMeshValidator> validator;
  validator->SetInputData(mesh);
  for (auto _ : state)
  {
    validator->Modified();
    validator->Update();
    benchmark::DoNotOptimize(validator->GetOutput()->GetNumberOfPoints());
  }
  state.SetItemsProcessed(state.iterations() * mesh->GetNumberOfPolys());
}
BENCHMARK(BM_vtkPQMeshValidator)
  ->Arg(20000)
  ->Arg(80000)
  ->Arg(320000)
  ->Unit(benchmark::kMillisecond);

void BM_vtkPolyDataNormals(benchmark::State& state)
{
  vtkPolyData* mesh = Torus(static_cast<int>(state.range(0)));
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->ConsistencyOn();
  for (auto _ : state)
  {
    normals->Modified();
    normals->Update();
    benchmark::DoNotOptimize(normals->GetOutput()->GetNumberOfPoints());
  }
  state.SetItemsProcessed(state.iterations() * mesh->GetNumberOfPolys());
}
BENCHMARK(BM_vtkPolyDataNormals)
  ->Arg(20000)
  ->Arg(80000)
  ->Arg(320000)
  ->Unit(benchmark::kMillisecond);

void BM_ReadSharedFile(benchmark::State& state, const char* name)
{
  const std::string path = std::string(PQMESH_SHARED_DIR) + "/data/" + name;
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError("no shared data");
    return;
  }
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(path.c_str());
  for (auto _ : state)
  {
    reader->Modified();
    reader->Update();
    benchmark::DoNotOptimize(reader->GetOutput()->GetNumberOfPolys());
  }
  state.SetBytesProcessed(
    static_cast<std::int64_t>(state.iterations() * std::filesystem::file_size(path)));
}
BENCHMARK_CAPTURE(BM_ReadSharedFile, obj, "spot.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadSharedFile, off, "Concerthall.off")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadSharedFile, stl, "bumpytorus.stl")->Unit(benchmark::kMillisecond);

} // namespace
} // namespace pqmesh
