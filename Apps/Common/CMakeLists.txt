# PQMesh::App: what the pqmesh program and pqmesh-studio share: the pipeline as one object
# (Pipeline), `pqmesh run`'s options and config files (RunOptions, RunConfig), every stage's
# options as CLI11 registers and the filters apply them (StageOptions), and the support of
# a command (errors and exit codes, reading and writing meshes, progress).
add_library(PQMeshApp STATIC
  CommandSupport.cxx
  CommandSupport.h
  CurvatureStageOptions.cxx
  LineStageOptions.cxx
  Pipeline.cxx
  Pipeline.h
  PlanarizeStageOptions.cxx
  QuadStageOptions.cxx
  RelativeStageOptions.cxx
  RunConfig.cxx
  RunConfig.h
  StageOptions.cxx
  StageOptions.h
  UmbilicStageOptions.cxx)
add_library(PQMesh::App ALIAS PQMeshApp)
target_include_directories(PQMeshApp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PQMeshApp
  PUBLIC
    CLI11::CLI11
    PQMesh::Core
    PQMesh::Filters
    VTK::CommonCore
    nlohmann_json::nlohmann_json
  PRIVATE
    PQMesh::Rendering
    VTK::CommonDataModel
    VTK::CommonExecutionModel)
target_compile_options(PQMeshApp PRIVATE ${PQMESH_WARNINGS})
