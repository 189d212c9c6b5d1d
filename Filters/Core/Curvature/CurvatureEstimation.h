// One entry point to the curvature estimators: vertex normals, the chosen estimator, optional
// smoothing. What vtkPQCurvatureTensor and `pqmesh curvature` call.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Curvature/IntegralInvariantCurvature.h"
#include "Curvature/JetFitCurvature.h"

#include <string>

namespace pqmesh
{

enum class CurvatureMethod
{
  JetFit,             ///< the default: most accurate on clean meshes (JetFitCurvature.h)
  FaceTensors,        ///< fastest, least accurate (FaceTensorCurvature.h)
  IntegralInvariants, ///< for noisy input (IntegralInvariantCurvature.h)
};

/// "jet", "face", "ii".
const char* ToString(CurvatureMethod method);
/// Parses "jet", "face" or "ii"; false for anything else.
bool ParseCurvatureMethod(const std::string& text, CurvatureMethod& method);

struct CurvatureOptions
{
  CurvatureMethod Method = CurvatureMethod::JetFit;
  JetFitOptions Jet;
  IntegralInvariantOptions Integral;
  /// Iterations of confidence-weighted Laplacian smoothing afterwards (CurvatureSmoothing.h).
  int SmoothingIterations = 0;
  /// Called from the worker threads, one at a time.
  ProgressCallback Progress;
};

/// Components with fewer vertices than this are too small to have a curvature: their vertices
/// are invalid whatever the method.
inline constexpr Index kMinComponentVertices = 10;

/// Angle-weighted vertex normals, then the estimator, then the smoothing. Throws InputError for
/// unusable options and CancelledError when the progress callback asks to stop.
CurvatureField EstimateCurvature(const TriangleMesh& mesh, const CurvatureOptions& options = {});

} // namespace pqmesh
