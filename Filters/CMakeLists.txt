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
  SOURCES vtkPQErrorCode.cxx vtkPQConversion.cxx vtkPQFilterSupport.cxx
  HEADERS vtkPQErrorCode.h
  # Not wrapped: C++ constants, and conversions that use Eigen.
  NOWRAP_HEADERS vtkPQArrayNames.h vtkPQConversion.h
  PRIVATE_HEADERS vtkPQFilterSupport.h)
vtk_module_link(PQMesh::Filters PRIVATE PQMesh::Core PQMesh::Data)
# The public headers take their defaults and ranges from Core's Eigen-free Options headers
# (e.g. Curvature/CurvatureOptions.h): their folder is on the include path of every user.
vtk_module_include(PQMesh::Filters PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core>")
vtk_module_compile_options(PQMesh::Filters PRIVATE ${PQMESH_WARNINGS})
