set(sources TestHostileInput.cxx TestPqmeshCommand.cxx TestZoo.cxx)
# Always registered: without ../shared/data its tests show as skipped.
list(APPEND sources TestPqmeshSharedData.cxx)
pqmesh_add_gtest(PQMeshAppsTests
  SOURCES ${sources}
  LIBRARIES PQMeshTestSupportVTK PQMesh::Filters nlohmann_json::nlohmann_json VTK::IOImage
    VTK::CommonDataModel
  LABELS apps)
target_compile_definitions(PQMeshAppsTests PRIVATE PQMESH_EXECUTABLE="$<TARGET_FILE:pqmesh>")
add_dependencies(PQMeshAppsTests pqmesh)

if (TARGET pqmesh-studio)
  pqmesh_add_gtest(PQMeshStudioTests
    SOURCES TestStudio.cxx
    LIBRARIES PQMeshTestSupportVTK PQMesh::Filters nlohmann_json::nlohmann_json VTK::IOImage VTK::CommonDataModel
    LABELS apps)
  target_compile_definitions(PQMeshStudioTests PRIVATE PQMESH_EXECUTABLE="$<TARGET_FILE:pqmesh>"
    PQMESH_STUDIO_EXECUTABLE="$<TARGET_FILE:pqmesh-studio>")
  add_dependencies(PQMeshStudioTests pqmesh pqmesh-studio)
endif ()

if (PQMESH_HAVE_SHARED)
  # the command-line and array contract (Documentation/cli.md, conventions.md), checked by the shared script.
  add_test(NAME contract
    COMMAND "${Python3_EXECUTABLE}" "${PQMESH_SHARED_DIR}/checks/contract.py" "$<TARGET_FILE:pqmesh>")
  set_tests_properties(contract PROPERTIES LABELS apps TIMEOUT 600)
else ()
  pqmesh_add_skipped_test(contract apps)
endif ()
