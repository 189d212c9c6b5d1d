# Curvature (stage 1): the per-vertex curvature tensor by jet fit, face tensors or integral
# invariants, its smoothing, and the per-face plane tensors later stages interpolate.
pqmesh_core_folder(Curvature
  DEPENDS Support Mesh
  HEADERS
    CurvatureEstimation.h
    CurvatureField.h
    CurvatureOptions.h
    CurvatureSmoothing.h
    FacePlaneTensors.h
    FaceTensorCurvature.h
    IntegralInvariantCurvature.h
    JetFitCurvature.h
    NoiseEstimation.h
  SOURCES
    CurvatureEstimation.cxx
    CurvatureField.cxx
    CurvatureSmoothing.cxx
    FacePlaneTensors.cxx
    FaceTensorCurvature.cxx
    IntegralInvariantCurvature.cxx
    JetFitCurvature.cxx
    NoiseEstimation.cxx
)
