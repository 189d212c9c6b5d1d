cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian's VTK 9.1 needs it to find VTK::mpi.
project(PQMesh
  VERSION 0.1.0
  DESCRIPTION "Planar quad meshes from relative principal curvature lines"
  LANGUAGES C CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(PQMESH_USE_VTK "Build the VTK modules, the pqmesh program and their tests (OFF: Filters/Core only)" ON)
option(PQMESH_WRAP_PYTHON "Wrap the VTK modules for Python (package 'pqmesh')" ON)
option(PQMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PQMESH_FUZZ "Build the libFuzzer targets (Clang only; with ASan and UBSan)" OFF)
option(BUILD_TESTING "Build the tests" ON)
option(PQMESH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PQMESH_BUILD_STUDIO "Build pqmesh-studio, the Qt 5 app (needs PQMESH_USE_VTK)" ON)
set(PQMESH_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
  "The shared folder with the test meshes (data/) and the contract check (checks/)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# The VTK modules are shared libraries so that Python can load them.
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Warnings for our own targets only (not for VTK's generated wrapping code).
set(PQMESH_WARNINGS -Wall -Wextra)
if (PQMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

if (PQMESH_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PQMESH_FUZZ needs Clang (the preset \"fuzz\" uses clang++-14)")
  endif ()
  # Coverage instrumentation for everything; the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# CHOLMOD (Debian's libsuitesparse-dev has no CMake package): the planarizer's sparse Cholesky.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

set(PQMESH_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/pqmesh")

add_subdirectory(Filters/Core)
add_subdirectory(Data)

if (PQMESH_USE_VTK)
  set(pqmesh_studio_components)
  if (PQMESH_BUILD_STUDIO)
    # Here, not in Apps/studio: VTK's imported targets live in this scope, and
    # VTK::GUISupportQt's link interface names Qt's targets.
    find_package(Qt5 5.12 REQUIRED COMPONENTS Widgets Concurrent OpenGL)
    set(pqmesh_studio_components GUISupportQt)
  endif ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${pqmesh_studio_components}
    CommonCore CommonDataModel CommonExecutionModel CommonMisc
    FiltersCore FiltersGeneral FiltersSources
    IOCore IOGeometry IOLegacy IOPLY IOXML IOImage
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
    ImagingCore TestingRendering
    OPTIONAL_COMPONENTS Python WrappingPythonCore)

  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
                 "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
    REQUEST_MODULES PQMesh::Filters PQMesh::Rendering
    PROVIDES_MODULES pqmesh_modules
    ENABLE_TESTS OFF)
  vtk_module_build(
    MODULES ${pqmesh_modules}
    PACKAGE PQMesh
    INSTALL_EXPORT PQMesh
    VERSION "${PROJECT_VERSION}"
    SOVERSION 0
    CMAKE_DESTINATION "${PQMESH_CMAKE_DESTINATION}"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh"
    TEST_DIRECTORY_NAME "NONE")

  if (PQMESH_WRAP_PYTHON)
    if (NOT TARGET VTK::WrappingPythonCore)
      message(FATAL_ERROR "PQMESH_WRAP_PYTHON is ON but VTK has no Python wrapping (install python3-vtk9)")
    endif ()
    find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import vtkmodules"
      RESULT_VARIABLE pqmesh_vtkmodules_missing OUTPUT_QUIET ERROR_QUIET)
    if (pqmesh_vtkmodules_missing)
      message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import vtkmodules: configure with "
        "-DPython3_EXECUTABLE=/usr/bin/python3 (Debian's VTK bindings)")
    endif ()
    # Debian's layout (/usr/lib/python3/dist-packages); other prefixes need PYTHONPATH.
    set(PQMESH_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
      "Where the Python package 'pqmesh' goes, relative to the prefix")
    vtk_module_wrap_python(
      MODULES ${pqmesh_modules}
      TARGET PQMesh::Python
      WRAPPED_MODULES pqmesh_wrapped_modules
      PYTHON_PACKAGE pqmesh
      MODULE_DESTINATION "${PQMESH_PYTHON_DESTINATION}"
      LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      CMAKE_DESTINATION "${PQMESH_CMAKE_DESTINATION}"
      INSTALL_EXPORT PQMeshPython
      BUILD_STATIC OFF)
    # The package's __init__.py gathers our wrapped classes under 'pqmesh'.
    configure_file(Filters/Python/__init__.py
      "${CMAKE_BINARY_DIR}/${PQMESH_PYTHON_DESTINATION}/pqmesh/__init__.py" COPYONLY)
    # pqmesh.names: the array names of Filters/vtkPQArrayNames.h for Python (the wrappers do not
    # export namespace constants), generated from it so that a name is written once.
    file(STRINGS Filters/vtkPQArrayNames.h pqmesh_name_lines
      REGEX "^inline constexpr const char\\* [A-Za-z0-9]+ = \"[A-Za-z0-9]+\";")
    set(pqmesh_names_py "\"\"\"The names of the arrays pqmesh's stages write and read (generated from Filters/vtkPQArrayNames.h).\"\"\"\n")
    foreach (pqmesh_line IN LISTS pqmesh_name_lines)
      string(REGEX REPLACE "^inline constexpr const char\\* ([A-Za-z0-9]+) = \"([A-Za-z0-9]+)\";$"
        "\\1 = \"\\2\"\n" pqmesh_entry "${pqmesh_line}")
      string(APPEND pqmesh_names_py "${pqmesh_entry}")
    endforeach ()
    set(pqmesh_names_file "${CMAKE_BINARY_DIR}/${PQMESH_PYTHON_DESTINATION}/pqmesh/names.py")
    file(WRITE "${pqmesh_names_file}.new" "${pqmesh_names_py}")
    configure_file("${pqmesh_names_file}.new" "${pqmesh_names_file}" COPYONLY)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS Filters/vtkPQArrayNames.h)
    install(FILES Filters/Python/__init__.py "${pqmesh_names_file}"
      DESTINATION "${PQMESH_PYTHON_DESTINATION}/pqmesh" COMPONENT python)
    install(EXPORT PQMeshPython NAMESPACE PQMesh::
      FILE PQMeshPython-targets.cmake DESTINATION "${PQMESH_CMAKE_DESTINATION}")
    set(PQMESH_PYTHONPATH "${CMAKE_BINARY_DIR}/${PQMESH_PYTHON_DESTINATION}")
  endif ()

  find_package(CLI11 REQUIRED)
  add_subdirectory(Apps)
endif ()

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
if (PQMESH_FUZZ)
  enable_testing()
  add_subdirectory(Testing/Fuzz)
endif ()

install(DIRECTORY Documentation/ DESTINATION "${CMAKE_INSTALL_DOCDIR}")

# find_package(PQMesh) for an installed tree.
configure_package_config_file(PQMeshConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${PQMESH_CMAKE_DESTINATION}/PQMeshConfig.cmake"
  INSTALL_DESTINATION "${PQMESH_CMAKE_DESTINATION}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${PQMESH_CMAKE_DESTINATION}/PQMeshConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${PQMESH_CMAKE_DESTINATION}/PQMeshConfig.cmake"
  "${CMAKE_BINARY_DIR}/${PQMESH_CMAKE_DESTINATION}/PQMeshConfigVersion.cmake"
  DESTINATION "${PQMESH_CMAKE_DESTINATION}")
if (NOT PQMESH_USE_VTK)
  install(EXPORT PQMesh NAMESPACE PQMesh:: FILE PQMesh-targets.cmake
    DESTINATION "${PQMESH_CMAKE_DESTINATION}")
endif ()
