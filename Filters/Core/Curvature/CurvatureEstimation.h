// One entry point to the curvature estimators: vertex normals, the chosen estimator, optional
// smoothing. What vtkPQCurvatureTensor and `pqmesh curvature` call.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Curvature/CurvatureOptions.h"
#include "Curvature/IntegralInvariantCurvature.h"
#include "Curvature/JetFitCurvature.h"
#include "Curvature/NoiseEstimation.h"

#include <string>

namespace pqmesh
{

/// Components with fewer vertices than this are too small to have a curvature: their vertices
/// are invalid whatever the method.
inline constexpr Index kMinComponentVertices = 10;

/// Why a method ran.
enum class CurvatureChoiceReason
{
  Requested, ///< the options named it
  Clean,     ///< Automatic: the noise level is below kCleanNoiseLevel (the jet)
  Noisy,     ///< Automatic: noisy input (the integral invariants)
  /// Automatic: the small fits leave a residual, but a quartic over 6 mean edge lengths cannot
  /// follow the surface to within it (the residual is the surface's own detail at this
  /// resolution, not noise; a coarse mesh of a detailed shape): the jet.
  Unresolved,
};

/// "requested", "clean input", "noisy input", "surface detail, not noise".
const char* ToString(CurvatureChoiceReason reason);

/// How a curvature field was estimated.
struct CurvatureChoice
{
  CurvatureChoiceReason Reason = CurvatureChoiceReason::Requested;
  /// The options the estimate ran with (never Method Automatic).
  CurvatureOptions Options;
  /// The input's noise, estimated whatever the method (NoiseEstimation.h).
  NoiseEstimate Noise;
  /// The radius of the neighbourhood each vertex's estimate depends on, in model units: the
  /// integral-invariant radius (the largest with several scales), the jet's rings times the
  /// mean edge length, one mean edge length for face tensors. Features closer than this are
  /// not resolved (stage 3's automatic cancellation distance uses it).
  double Scale = 0;
};

/// Angle-weighted vertex normals, the noise estimate, then the estimator (Automatic: chosen by
/// the noise, see CurvatureChoiceReason), then the smoothing. Throws InputError for unusable
/// options and CancelledError when the progress callback asks to stop. `choice`, when given,
/// receives what ran.
CurvatureField EstimateCurvature(const TriangleMesh& mesh, const CurvatureOptions& options = {},
  CurvatureChoice* choice = nullptr);

} // namespace pqmesh
