# PQMesh::Rendering: scenes of pqmesh results rendered offscreen to PNG.
vtk_module_add_module(PQMesh::Rendering
  CLASSES vtkPQScene)
vtk_module_link(PQMesh::Rendering PRIVATE PQMesh::Core)
vtk_module_compile_options(PQMesh::Rendering PRIVATE ${PQMESH_WARNINGS})
