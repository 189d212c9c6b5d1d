# PQMesh::Filters: the pqmesh stages as VTK filters (thin wrappers over PQMesh::Core), and I/O.
set(classes
  vtkPQConformalParameterization
  vtkPQCurvatureLineTracer
  vtkPQCurvatureTensor
  vtkPQDefaultSurfaceSource
  vtkPQMeshReader
  vtkPQMeshValidator
  vtkPQMeshWriter
  vtkPQMessageCollector
  vtkPQPlanarizer
  vtkPQQuadExtractor
  vtkPQRelativeCurvature
  vtkPQRelativeSphere
  vtkPQUmbilicDetector)
vtk_module_add_module(PQMesh::Filters
  CLASSES ${classes}
  SOURCES vtkPQErrorCode.cxx vtkPQCoreConversion.cxx
  HEADERS vtkPQErrorCode.h
  NOWRAP_HEADERS vtkPQArrayNames.h
  PRIVATE_HEADERS vtkPQCoreConversion.h)
vtk_module_link(PQMesh::Filters PRIVATE PQMesh::Core PQMesh::Data)
vtk_module_compile_options(PQMesh::Filters PRIVATE ${PQMESH_WARNINGS})
