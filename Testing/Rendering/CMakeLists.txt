pqmesh_add_gtest(PQMeshRenderingTests
  SOURCES TestScene.cxx
  LIBRARIES PQMeshTestSupportVTK PQMesh::Filters PQMesh::Rendering
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::IOImage VTK::ImagingCore VTK::FiltersSources
  LABELS rendering)
vtk_module_autoinit(TARGETS PQMeshRenderingTests MODULES PQMesh::Rendering VTK::RenderingOpenGL2)
