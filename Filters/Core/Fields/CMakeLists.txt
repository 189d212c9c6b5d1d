# Fields: globally smoothest line fields, their conjugate pair, per-face frame fields and their
# topology, and the conformal map of a disc (with the spectral solvers they share).
pqmesh_core_folder(Fields
  DEPENDS Support Mesh Curvature Umbilics
  HEADERS
    ConformalParameterization.h
    ConjugateLineField.h
    DomainOptions.h
    FrameFieldTopology.h
    LineFieldOptions.h
    SmoothLineField.h
    SpectralSolvers.h
  SOURCES
    ConformalParameterization.cxx
    ConjugateLineField.cxx
    FrameFieldTopology.cxx
    SmoothLineField.cxx
    SpectralSolvers.cxx
)
