# Google Benchmark programs. `ctest -L benchmark` runs each briefly (a smoke test that they
# work); measure with the programs themselves, e.g.
#   build/release/bin/PQMeshCoreBenchmarks --benchmark_repetitions=5
find_package(benchmark REQUIRED)
add_executable(PQMeshCoreBenchmarks BenchmarkMeshCore.cxx)
target_link_libraries(PQMeshCoreBenchmarks PRIVATE PQMeshTestSupport benchmark::benchmark_main)
target_compile_options(PQMeshCoreBenchmarks PRIVATE ${PQMESH_WARNINGS})
target_compile_definitions(PQMeshCoreBenchmarks PRIVATE PQMESH_SHARED_DIR="${PQMESH_SHARED_DIR}")
add_test(NAME benchmark-core COMMAND PQMeshCoreBenchmarks --benchmark_min_time=0.01)
set_tests_properties(benchmark-core PROPERTIES LABELS benchmark)

if (PQMESH_USE_VTK)
  add_executable(PQMeshFiltersBenchmarks BenchmarkFilters.cxx)
  target_link_libraries(PQMeshFiltersBenchmarks PRIVATE PQMeshTestSupportVTK PQMesh::Filters
    VTK::FiltersCore benchmark::benchmark_main)
  target_compile_options(PQMeshFiltersBenchmarks PRIVATE ${PQMESH_WARNINGS})
  target_compile_definitions(PQMeshFiltersBenchmarks PRIVATE PQMESH_SHARED_DIR="${PQMESH_SHARED_DIR}")
  add_test(NAME benchmark-filters COMMAND PQMeshFiltersBenchmarks --benchmark_min_time=0.01)
  set_tests_properties(benchmark-filters PROPERTIES LABELS benchmark)
endif ()
