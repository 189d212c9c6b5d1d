# Mesh: the triangle mesh and its adjacency, validation, polygon meshes and their quality,
# normals, k-d trees, the nearest point on the surface, even samples.
pqmesh_core_folder(Mesh
  DEPENDS Support
  HEADERS
    EvenSamples.h
    GrowingPointIndex.h
    MeshOptions.h
    MeshValidation.h
    PointIndex.h
    PolygonMesh.h
    PolygonQuality.h
    SurfaceLocator.h
    TriangleGeometry.h
    TriangleMesh.h
    VertexNormals.h
  SOURCES
    EvenSamples.cxx
    GrowingPointIndex.cxx
    MeshValidation.cxx
    PointIndex.cxx
    PolygonMesh.cxx
    PolygonQuality.cxx
    SurfaceLocator.cxx
    TriangleGeometry.cxx
    TriangleMesh.cxx
    VertexNormals.cxx
)
