# PQMesh::Core: the algorithms, plain C++17 on Eigen (and nanoflann, Spectra, CHOLMOD, TBB), no
# VTK. One folder per concern; each folder's CMakeLists.txt lists its files and the folders it
# may include from (pqmesh_core_folder), and the layering test (Testing/Layering) checks every
# #include against that list. Documentation/architecture.md draws the graph.
add_library(PQMeshCore STATIC)
add_library(PQMesh::Core ALIAS PQMeshCore)
set_target_properties(PQMeshCore PROPERTIES EXPORT_NAME Core)
target_compile_features(PQMeshCore PUBLIC cxx_std_17)
target_include_directories(PQMeshCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core>")
target_link_libraries(PQMeshCore
  PUBLIC Eigen3::Eigen
  PRIVATE nanoflann::nanoflann TBB::tbb nlohmann_json::nlohmann_json "${CHOLMOD_LIBRARY}")
target_include_directories(PQMeshCore SYSTEM PRIVATE "${CHOLMOD_INCLUDE_DIR}")
target_compile_options(PQMeshCore PRIVATE ${PQMESH_WARNINGS})

# pqmesh_core_folder(<name> DEPENDS <folders> HEADERS <files> SOURCES <files>): the files of
# the folder <name> (built into PQMesh::Core, headers installed as <name>/<file>) and the
# folders its files may include (besides their own).
function (pqmesh_core_folder name)
  cmake_parse_arguments(arg "" "" "DEPENDS;HEADERS;SOURCES" ${ARGN})
  target_sources(PQMeshCore PRIVATE ${arg_SOURCES} ${arg_HEADERS})
  install(FILES ${arg_HEADERS} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core/${name}")
  string(REPLACE ";" "," depends "${arg_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY PQMESH_CORE_FOLDERS "${name}:${depends}")
endfunction ()

# Bottom up: a folder depends only on folders above it.
add_subdirectory(Support)
add_subdirectory(Mesh)
add_subdirectory(IO)
add_subdirectory(Curvature)
add_subdirectory(Relative)
add_subdirectory(Umbilics)
add_subdirectory(Fields)
add_subdirectory(Grid)
add_subdirectory(Lines)
add_subdirectory(Quads)
add_subdirectory(Planarization)

install(TARGETS PQMeshCore EXPORT PQMesh
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core")
