# pqmesh-studio: the Qt 5 inspection and design app. It shares the pipeline and the stages'
# options with the pqmesh program (PQMesh::App, Apps/Common), so that a session is a
# `pqmesh run --config` file.
# Qt 5 and VTK::GUISupportQt are found by the top-level CMakeLists.txt.

add_executable(pqmesh-studio
  main.cxx
  OptionPanel.cxx
  OptionPanel.h
  SphereEditor.cxx
  SphereEditor.h
  StudioLayers.cxx
  StudioRunner.cxx
  StudioScript.cxx
  StudioSupport.cxx
  StudioSupport.h
  StudioWindow.cxx
  StudioWindow.h)
set_target_properties(pqmesh-studio PROPERTIES AUTOMOC ON)
target_link_libraries(pqmesh-studio
  PRIVATE
    PQMesh::App
    PQMesh::Core
    PQMesh::Filters
    PQMesh::Rendering
    Qt5::Widgets
    Qt5::Concurrent
    VTK::GUISupportQt
    VTK::RenderingOpenGL2
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    nlohmann_json::nlohmann_json)
target_compile_options(pqmesh-studio PRIVATE ${PQMESH_WARNINGS})
target_compile_definitions(pqmesh-studio PRIVATE PQMESH_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS pqmesh-studio MODULES PQMesh::Filters PQMesh::Rendering
  VTK::RenderingOpenGL2 VTK::GUISupportQt)
install(TARGETS pqmesh-studio RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
