# The test suite: GoogleTest programs registered with CTest, one per module folder, plus
# command-line, Python, install and contract tests.
find_package(GTest REQUIRED)
include(GoogleTest)

if (EXISTS "${PQMESH_SHARED_DIR}/data/SOURCES.md")
  set(PQMESH_HAVE_SHARED ON)
else ()
  set(PQMESH_HAVE_SHARED OFF)
  message(WARNING "No shared data at PQMESH_SHARED_DIR='${PQMESH_SHARED_DIR}': the tests on "
    "../shared/data and the contract check are skipped")
endif ()

# pqmesh_add_skipped_test(<name> <label>): a test that needs ../shared/data, registered as
# skipped when it is absent (it shows in CTest's summary instead of vanishing).
function (pqmesh_add_skipped_test name label)
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}" -E echo "skipped: no shared data at ${PQMESH_SHARED_DIR}")
  set_tests_properties(${name} PROPERTIES LABELS ${label}
    SKIP_REGULAR_EXPRESSION "skipped: no shared data")
endfunction ()

# pqmesh_add_gtest(<name> SOURCES ... LIBRARIES ... [LABELS ...]): a GoogleTest program whose
# tests are registered one by one with CTest.
function (pqmesh_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${arg_LIBRARIES})
  target_compile_options(${name} PRIVATE ${PQMESH_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    PQMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PQMESH_SHARED_DIR="${PQMESH_SHARED_DIR}"
    PQMESH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${arg_LABELS}")
endfunction ()

add_subdirectory(Support)
add_subdirectory(Core)
add_subdirectory(Layering)
if (PQMESH_USE_VTK)
  add_subdirectory(Filters)
  add_subdirectory(Rendering)
  add_subdirectory(Apps)
  if (PQMESH_WRAP_PYTHON AND NOT PQMESH_SANITIZE)
    add_subdirectory(Python)
  endif ()
  if (NOT PQMESH_SANITIZE) # a consumer built without sanitizers cannot link instrumented libraries
    add_subdirectory(Install)
  endif ()
endif ()
if (PQMESH_BUILD_BENCHMARKS AND NOT PQMESH_SANITIZE) # timings under sanitizers mean nothing
  add_subdirectory(Benchmarks)
endif ()
