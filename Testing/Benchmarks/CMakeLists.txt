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

add_executable(PQMeshCurvatureBenchmarks BenchmarkCurvature.cxx)
target_link_libraries(PQMeshCurvatureBenchmarks PRIVATE PQMeshTestSupport benchmark::benchmark_main)
target_compile_options(PQMeshCurvatureBenchmarks PRIVATE ${PQMESH_WARNINGS})
# The smoke test runs the smallest size only: the 1M-vertex cases take minutes.
add_test(NAME benchmark-curvature
  COMMAND PQMeshCurvatureBenchmarks --benchmark_min_time=0.01 "--benchmark_filter=vertices:20000/")
set_tests_properties(benchmark-curvature PROPERTIES LABELS benchmark)

add_executable(PQMeshUmbilicBenchmarks BenchmarkUmbilics.cxx)
target_link_libraries(PQMeshUmbilicBenchmarks PRIVATE PQMeshTestSupport benchmark::benchmark_main)
target_compile_options(PQMeshUmbilicBenchmarks PRIVATE ${PQMESH_WARNINGS})
add_test(NAME benchmark-umbilics
  COMMAND PQMeshUmbilicBenchmarks --benchmark_min_time=0.01 "--benchmark_filter=vertices:10000/")
set_tests_properties(benchmark-umbilics PROPERTIES LABELS benchmark)

add_executable(PQMeshLineBenchmarks BenchmarkLines.cxx)
target_link_libraries(PQMeshLineBenchmarks PRIVATE PQMeshTestSupport benchmark::benchmark_main)
target_compile_options(PQMeshLineBenchmarks PRIVATE ${PQMESH_WARNINGS})
add_test(NAME benchmark-lines
  COMMAND PQMeshLineBenchmarks --benchmark_min_time=0.01 "--benchmark_filter=surface:0/threads:2")
set_tests_properties(benchmark-lines PROPERTIES LABELS benchmark)

add_executable(PQMeshLineFieldBenchmarks BenchmarkLineFields.cxx)
target_link_libraries(PQMeshLineFieldBenchmarks PRIVATE PQMeshTestSupport benchmark::benchmark_main)
target_compile_options(PQMeshLineFieldBenchmarks PRIVATE ${PQMESH_WARNINGS})
add_test(NAME benchmark-line-fields
  COMMAND PQMeshLineFieldBenchmarks --benchmark_min_time=0.01 "--benchmark_filter=vertices:10000$")
set_tests_properties(benchmark-line-fields PROPERTIES LABELS benchmark)

add_executable(PQMeshGridBenchmarks BenchmarkGrid.cxx)
target_link_libraries(PQMeshGridBenchmarks PRIVATE PQMeshTestSupport benchmark::benchmark_main)
target_compile_options(PQMeshGridBenchmarks PRIVATE ${PQMESH_WARNINGS})
add_test(NAME benchmark-grid
  COMMAND PQMeshGridBenchmarks --benchmark_min_time=0.01 "--benchmark_filter=edge_cm:40")
set_tests_properties(benchmark-grid PROPERTIES LABELS benchmark)

add_executable(PQMeshPlanarizationBenchmarks BenchmarkPlanarization.cxx)
target_link_libraries(PQMeshPlanarizationBenchmarks PRIVATE PQMeshTestSupport
  benchmark::benchmark_main)
target_compile_options(PQMeshPlanarizationBenchmarks PRIVATE ${PQMESH_WARNINGS})
# The smoke test runs the 10k-quad net only.
add_test(NAME benchmark-planarization
  COMMAND PQMeshPlanarizationBenchmarks "--benchmark_filter=BM_PlanarizeNet/quads:10000/")
set_tests_properties(benchmark-planarization PROPERTIES LABELS benchmark)

if (PQMESH_USE_VTK)
  add_executable(PQMeshFiltersBenchmarks BenchmarkFilters.cxx)
  target_link_libraries(PQMeshFiltersBenchmarks PRIVATE PQMeshTestSupportVTK PQMesh::Filters
    VTK::FiltersCore benchmark::benchmark_main)
  target_compile_options(PQMeshFiltersBenchmarks PRIVATE ${PQMESH_WARNINGS})
  target_compile_definitions(PQMeshFiltersBenchmarks PRIVATE PQMESH_SHARED_DIR="${PQMESH_SHARED_DIR}")
  add_test(NAME benchmark-filters COMMAND PQMeshFiltersBenchmarks --benchmark_min_time=0.01)
  set_tests_properties(benchmark-filters PROPERTIES LABELS benchmark)
endif ()

# Optional: our curvature estimators next to CGAL's Monge_via_jet_fitting on the same meshes
# (markdown tables for Documentation/curvature.md). Measure with
#   build/release/bin/PQMeshCurvaturePeer --vertices 25000
find_package(CGAL QUIET)
if (CGAL_FOUND)
  # CGAL's jet fitting needs its Eigen support (CGAL_EIGEN3_ENABLED): Eigen3 is found above.
  include(CGAL_Eigen3_support)
  add_executable(PQMeshCurvaturePeer CurvaturePeerCGAL.cxx CgalJetCurvature.cxx)
  target_link_libraries(PQMeshCurvaturePeer PRIVATE PQMeshTestSupport CGAL::CGAL
    CGAL::Eigen3_support)
  target_compile_options(PQMeshCurvaturePeer PRIVATE ${PQMESH_WARNINGS})
  add_test(NAME benchmark-curvature-peer
    COMMAND PQMeshCurvaturePeer --vertices 800 --repeat 1)
  set_tests_properties(benchmark-curvature-peer PROPERTIES LABELS benchmark)
  # Umbilics next to CGAL's (Documentation/umbilics.md): build/release/bin/PQMeshUmbilicPeer
  add_executable(PQMeshUmbilicPeer UmbilicPeerCGAL.cxx CgalJetCurvature.cxx)
  target_link_libraries(PQMeshUmbilicPeer PRIVATE PQMeshTestSupport CGAL::CGAL
    CGAL::Eigen3_support)
  target_compile_options(PQMeshUmbilicPeer PRIVATE ${PQMESH_WARNINGS})
  # At the documented size, with umbilics.md's clean-mesh comparison asserted (--check).
  add_test(NAME benchmark-umbilic-peer COMMAND PQMeshUmbilicPeer --vertices 20000 --check)
  set_tests_properties(benchmark-umbilic-peer PROPERTIES LABELS benchmark)
else ()
  message(STATUS "CGAL not found: skipping PQMeshCurvaturePeer (the CGAL curvature comparison)")
endif ()
