# PQMesh::Core: the algorithms, plain C++17 on Eigen and nanoflann, no VTK.
set(headers
  AtomicFile.h
  CurvatureEstimation.h
  CurvatureField.h
  CurvatureSmoothing.h
  Error.h
  EvenSamples.h
  FacePlaneTensors.h
  FaceTensorCurvature.h
  GrowingPointIndex.h
  CurvatureLineTracing.h
  InputFile.h
  IntegralInvariantCurvature.h
  JetFitCurvature.h
  LeakCheckExemption.h
  MeshRelativeSphere.h
  MeshValidation.h
  NormalMatching.h
  ObjReader.h
  OffReader.h
  Parallel.h
  ProcessMemory.h
  PointIndex.h
  PlyReader.h
  PolygonMesh.h
  Planarization.h
  PolygonQuality.h
  PrescribedUmbilics.h
  QuadExtraction.h
  Progress.h
  RelativeCurvature.h
  RelativeSphere.h
  SmoothLineField.h
  ParameterSpaceTracing.h
  ConformalParameterization.h
  SpectralSolvers.h
  ConjugateLineField.h
  SphericalHarmonicRotation.h
  SphericalHarmonics.h
  SphericalHarmonicsFile.h
  SurfaceLocator.h
  TokenStream.h
  TriangleGeometry.h
  TriangleMesh.h
  Types.h
  UmbilicDetection.h
  VertexNormals.h)
set(sources
  AtomicFile.cxx
  CurvatureEstimation.cxx
  CurvatureField.cxx
  CurvatureSmoothing.cxx
  EvenSamples.cxx
  FacePlaneTensors.cxx
  FaceTensorCurvature.cxx
  GrowingPointIndex.cxx
  CurvatureLineTracing.cxx
  InputFile.cxx
  IntegralInvariantCurvature.cxx
  JetFitCurvature.cxx
  MeshRelativeSphere.cxx
  MeshValidation.cxx
  NormalMatching.cxx
  ObjReader.cxx
  OffReader.cxx
  Parallel.cxx
  ProcessMemory.cxx
  PointIndex.cxx
  PlyReader.cxx
  PolygonMesh.cxx
  Planarization.cxx
  PolygonQuality.cxx
  PrescribedUmbilics.cxx
  QuadExtraction.cxx
  RelativeCurvature.cxx
  RelativeSphere.cxx
  SmoothLineField.cxx
  ParameterSpaceTracing.cxx
  ConformalParameterization.cxx
  SpectralSolvers.cxx
  ConjugateLineField.cxx
  SphericalHarmonicRotation.cxx
  SphericalHarmonics.cxx
  SphericalHarmonicsFile.cxx
  SurfaceLocator.cxx
  TriangleGeometry.cxx
  TriangleMesh.cxx
  UmbilicDetection.cxx
  VertexNormals.cxx)

add_library(PQMeshCore STATIC ${sources} ${headers})
add_library(PQMesh::Core ALIAS PQMeshCore)
set_target_properties(PQMeshCore PROPERTIES EXPORT_NAME Core)
target_compile_features(PQMeshCore PUBLIC cxx_std_17)
target_include_directories(PQMeshCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core>")
target_link_libraries(PQMeshCore
  PUBLIC Eigen3::Eigen
  PRIVATE nanoflann::nanoflann TBB::tbb nlohmann_json::nlohmann_json "${CHOLMOD_LIBRARY}")
target_include_directories(PQMeshCore SYSTEM PRIVATE "${CHOLMOD_INCLUDE_DIR}")
target_compile_options(PQMeshCore PRIVATE ${PQMESH_WARNINGS})

install(TARGETS PQMeshCore EXPORT PQMesh
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core")
install(FILES ${headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pqmesh/Core")
