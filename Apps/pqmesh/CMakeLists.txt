# The pqmesh command line program (Documentation/cli.md). The commands are a static library so
# that the command-line fuzzer (Testing/Fuzz/FuzzCommandLine.cxx) parses the same command line.
add_library(PQMeshCommandLine STATIC
  CommandLine.cxx
  CommandLine.h
  Commands.h
  CurvatureCommand.cxx
  ExtractCommand.cxx
  InfoCommand.cxx
  ParameterizeCommand.cxx
  PlanarizeCommand.cxx
  RelativeCommand.cxx
  RenderCommand.cxx
  RunCommand.cxx
  TraceCommand.cxx
  UmbilicsCommand.cxx)
target_include_directories(PQMeshCommandLine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PQMeshCommandLine
  PUBLIC
    PQMesh::App
  PRIVATE
    PQMesh::Rendering
    VTK::CommonDataModel
    VTK::CommonExecutionModel)
target_compile_options(PQMeshCommandLine PRIVATE ${PQMESH_WARNINGS})
target_compile_definitions(PQMeshCommandLine PRIVATE PQMESH_VERSION="${PROJECT_VERSION}")

add_executable(pqmesh main.cxx)
target_link_libraries(pqmesh PRIVATE PQMeshCommandLine PQMesh::Core)
target_compile_options(pqmesh PRIVATE ${PQMESH_WARNINGS})
vtk_module_autoinit(TARGETS pqmesh MODULES PQMesh::Filters PQMesh::Rendering)
install(TARGETS pqmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
