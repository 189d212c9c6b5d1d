# Test support (no VTK): analytic surfaces with exact truth, bad-mesh fixtures, files.
add_library(PQMeshTestSupport STATIC
  AnalyticSurfaces.cxx
  AnalyticSurfaces.h
  BadMeshes.cxx
  CurvatureErrors.cxx
  CurvatureErrors.h
  BadMeshes.h
  LineReport.cxx
  LineReport.h
  ReaderTestSupport.h
  SharedData.h
  TranslationalNets.cxx
  TranslationalNets.h
  UmbilicReport.cxx
  UmbilicReport.h)
target_include_directories(PQMeshTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PQMeshTestSupport PUBLIC PQMesh::Core PQMesh::Data)
target_compile_options(PQMeshTestSupport PRIVATE ${PQMESH_WARNINGS})

if (PQMESH_USE_VTK)
  # The VTK side: image regression and VTK versions of the fixtures.
  add_library(PQMeshTestSupportVTK STATIC
    ImageRegression.cxx
    ImageRegression.h
    VTKFixtures.cxx
    VTKFixtures.h)
  target_include_directories(PQMeshTestSupportVTK PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(PQMeshTestSupportVTK PUBLIC PQMeshTestSupport
    PQMesh::Filters PQMesh::Rendering
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::TestingRendering
    VTK::IOImage VTK::ImagingCore)
  target_compile_options(PQMeshTestSupportVTK PRIVATE ${PQMESH_WARNINGS})
endif ()
