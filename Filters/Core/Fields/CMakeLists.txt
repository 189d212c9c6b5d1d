# Fields: globally smoothest line fields, their conjugate pair, and the conformal map of a disc
# (with the spectral solvers they share).
pqmesh_core_folder(Fields
  DEPENDS Support Mesh Curvature Umbilics
  HEADERS
    ConformalParameterization.h
    ConjugateLineField.h
    DomainOptions.h
    LineFieldOptions.h
    SmoothLineField.h
    SpectralSolvers.h
  SOURCES
    ConformalParameterization.cxx
    ConjugateLineField.cxx
    SmoothLineField.cxx
    SpectralSolvers.cxx
)
