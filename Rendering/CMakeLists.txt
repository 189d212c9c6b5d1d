# PQMesh::Rendering: scenes of pqmesh results rendered offscreen to PNG.
vtk_module_add_module(PQMesh::Rendering
  CLASSES vtkPQRepresentation vtkPQScene)
find_package(X11 REQUIRED) # the scene opens its own X connection (vtkPQScene.cxx says why)
vtk_module_link(PQMesh::Rendering PRIVATE PQMesh::Core X11::X11)
vtk_module_compile_options(PQMesh::Rendering PRIVATE ${PQMESH_WARNINGS})
