pqmesh_add_gtest(PQMeshCoreTests
  SOURCES
    TestAnalyticSurfaces.cxx
    TestAtomicFile.cxx
    TestConformalParameterization.cxx
    TestCurvature.cxx
    TestCurvatureLines.cxx
    TestCutGraph.cxx
    TestDefaultSurface.cxx
    TestFrameFieldTopology.cxx
    TestIntegerGridExtraction.cxx
    TestLegacyVtkCheck.cxx
    TestMeshValidation.cxx
    TestMetamorphic.cxx
    TestNoiseEstimation.cxx
    TestObjReader.cxx
    TestOffReader.cxx
    TestParameterSpaceTracing.cxx
    TestPlanarization.cxx
    TestPlyReader.cxx
    TestPointIndex.cxx
    TestPolygonQuality.cxx
    TestQuadExtraction.cxx
    TestRelativeSphere.cxx
    TestSeamlessParameterization.cxx
    TestSmoothLineField.cxx
    TestSphericalHarmonics.cxx
    TestTriangleMesh.cxx
    TestUmbilics.cxx
    TestVertexNormals.cxx
  LIBRARIES PQMeshTestSupport
  LABELS core)

pqmesh_add_gtest(PQMeshAccuracyTests
  SOURCES TestCurvatureAccuracy.cxx TestUmbilicAccuracy.cxx
  LIBRARIES PQMeshTestSupport
  LABELS accuracy)
