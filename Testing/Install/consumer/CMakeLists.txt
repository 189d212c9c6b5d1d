# A user's project built against an installed pqmesh.
cmake_minimum_required(VERSION 3.16)
project(PQMeshConsumer LANGUAGES C CXX)
find_package(PQMesh REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE PQMesh::Filters PQMesh::Core)
vtk_module_autoinit(TARGETS consumer MODULES PQMesh::Filters)
