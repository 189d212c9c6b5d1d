# Umbilics (stage 3): umbilics of a tensor field, their index, type and separatrices.
pqmesh_core_folder(Umbilics
  DEPENDS Support Mesh Curvature
  HEADERS
    UmbilicDetection.h
    UmbilicOptions.h
  SOURCES
    UmbilicDetection.cxx
)
