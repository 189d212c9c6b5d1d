# Relative (stage 2): the relative sphere R in every representation, spherical harmonics,
# relative curvature, and R prescribed by umbilics.
pqmesh_core_folder(Relative
  DEPENDS Support Mesh IO Curvature
  HEADERS
    MeshRelativeSphere.h
    NormalMatching.h
    PrescribedUmbilics.h
    RelativeCurvature.h
    RelativeSphere.h
    RelativeSphereOptions.h
    SphericalHarmonicRotation.h
    SphericalHarmonics.h
    SphericalHarmonicsFile.h
  SOURCES
    MeshRelativeSphere.cxx
    NormalMatching.cxx
    PrescribedUmbilics.cxx
    RelativeCurvature.cxx
    RelativeSphere.cxx
    SphericalHarmonicRotation.cxx
    SphericalHarmonics.cxx
    SphericalHarmonicsFile.cxx
)
