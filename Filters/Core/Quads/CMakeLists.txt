# Quads (stage 5): the quad-dominant mesh of a line network. QuadNetwork.h is the extraction's
# internal graph, shared by its phases (vertices, edges, faces, repairs); PolygonCutting the
# 2D convex cuts.
pqmesh_core_folder(Quads
  DEPENDS Support Mesh Fields Lines
  HEADERS
    QuadExtraction.h
    QuadExtractionOptions.h
  SOURCES
    PolygonCutting.cxx
    PolygonCutting.h
    QuadEdges.cxx
    QuadExtraction.cxx
    QuadExtractionInPlane.cxx
    QuadFaces.cxx
    QuadNetwork.h
    QuadRepairs.cxx
    QuadVertices.cxx
)
