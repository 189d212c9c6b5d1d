# PQMesh::Data: generators of meshes (no VTK): the embedded default surface of `pqmesh run` and
# the irregular meshes of analytic surfaces the tests use.
set(headers
  DefaultSurface.h
  HeightField.h
  Random.h
  RingMesher.h)
set(sources
  DefaultSurface.cxx
  HeightField.cxx
  RingMesher.cxx)
add_library(PQMeshData STATIC ${sources} ${headers})
add_library(PQMesh::Data ALIAS PQMeshData)
set_target_properties(PQMeshData PROPERTIES EXPORT_NAME Data)
target_include_directories(PQMeshData PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Data>")
target_link_libraries(PQMeshData
  PUBLIC PQMesh::Core)
target_compile_options(PQMeshData PRIVATE ${PQMESH_WARNINGS})
install(TARGETS PQMeshData EXPORT PQMesh
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Data")
install(FILES ${headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Data")
