# Grid: the integer-grid map of a frame field (issue 28): the cut graph, and (next) the seamless
# parameterization, its integer rounding and the extraction of the quad mesh.
pqmesh_core_folder(Grid
  DEPENDS Support Mesh Curvature Fields
  HEADERS
    CutGraph.h
    IntegerGridExtraction.h
    MixedIntegerRounding.h
    SeamlessParameterization.h
  SOURCES
    CutGraph.cxx
    IntegerGridExtraction.cxx
    MixedIntegerRounding.cxx
    SeamlessParameterization.cxx
)
