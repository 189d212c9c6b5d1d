# The pqmesh command line program (DESIGN.md's contract).
add_executable(pqmesh
  main.cxx
  Commands.h
  CommandSupport.cxx
  CommandSupport.h
  CurvatureCommand.cxx
  ExtractCommand.cxx
  InfoCommand.cxx
  PlanarizeCommand.cxx
  RelativeCommand.cxx
  RenderCommand.cxx
  RunCommand.cxx
  TraceCommand.cxx
  UmbilicsCommand.cxx)
target_link_libraries(pqmesh PRIVATE
  PQMesh::Filters
  PQMesh::Rendering
  PQMesh::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_options(pqmesh PRIVATE ${PQMESH_WARNINGS})
target_compile_definitions(pqmesh PRIVATE PQMESH_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS pqmesh MODULES PQMesh::Filters PQMesh::Rendering)
install(TARGETS pqmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
