// One entry point to the curvature estimators: vertex normals, the chosen estimator, optional
// smoothing. What vtkPQCurvatureTensor and `pqmesh curvature` call.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Curvature/CurvatureOptions.h"
#include "Curvature/IntegralInvariantCurvature.h"
#include "Curvature/JetFitCurvature.h"

#include <string>

namespace pqmesh
{

/// Components with fewer vertices than this are too small to have a curvature: their vertices
/// are invalid whatever the method.
inline constexpr Index kMinComponentVertices = 10;

/// Angle-weighted vertex normals, then the estimator, then the smoothing. Throws InputError for
/// unusable options and CancelledError when the progress callback asks to stop.
CurvatureField EstimateCurvature(const TriangleMesh& mesh, const CurvatureOptions& options = {});

} // namespace pqmesh
