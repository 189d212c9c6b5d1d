# libFuzzer targets (preset "fuzz": clang-14 with ASan + UBSan). Each runs as a CTest test for
# a bounded time from its seed corpus in corpus/<name>; new inputs go to the build tree, never
# into the repository. A crash leaves crash-* in the build folder: add it to corpus/<name> and
# make it a regression test (Documentation/reliability.md).
set(PQMESH_FUZZ_SECONDS 45 CACHE STRING "How long each fuzz test runs in CTest")

function(pqmesh_add_fuzzer name corpus)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE PQMesh::Core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE ${PQMESH_WARNINGS})
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus-${corpus}")
  file(MAKE_DIRECTORY "${work}")
  add_test(NAME fuzz-${corpus}
    COMMAND ${name} -max_total_time=${PQMESH_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
      -print_final_stats=1 "${work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(fuzz-${corpus} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

if (TARGET PQMeshCommandLine)
  # The command line needs VTK (the fuzz preset builds it): the commands' library, not run.
  pqmesh_add_fuzzer(FuzzCommandLine cli)
  target_link_libraries(FuzzCommandLine PRIVATE PQMeshCommandLine)
  vtk_module_autoinit(TARGETS FuzzCommandLine MODULES PQMesh::Filters PQMesh::Rendering)
endif ()
pqmesh_add_fuzzer(FuzzOffReader off)
pqmesh_add_fuzzer(FuzzObjReader obj)
pqmesh_add_fuzzer(FuzzPlyReader ply)
pqmesh_add_fuzzer(FuzzMeshPipeline mesh)
pqmesh_add_fuzzer(FuzzSphericalHarmonicsFile sh)
pqmesh_add_fuzzer(FuzzLegacyVtkCheck vtk)
