set(sources
  TestMeshReaderWriter.cxx
  TestConformalParameterizationFilter.cxx
  TestCurvatureLineTracer.cxx
  TestCurvatureTensor.cxx
  TestRelativeCurvature.cxx
  TestMeshValidator.cxx
  TestNormalsPeer.cxx
  TestOptionDefaults.cxx
  TestPlanarizer.cxx
  TestQuadExtractor.cxx
  TestSources.cxx
  TestUmbilicDetector.cxx)
# Always registered: without ../shared/data its tests show as skipped.
list(APPEND sources TestSharedData.cxx)
pqmesh_add_gtest(PQMeshFiltersTests
  SOURCES ${sources}
  LIBRARIES PQMeshTestSupportVTK PQMesh::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources
    VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy
  LABELS filters)
