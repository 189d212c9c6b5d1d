// Stage 1's options: the estimators, their defaults and ranges (OptionRange.h). No Eigen: the
// VTK filter and the command line take their defaults and ranges from here.
#pragma once

#include "Support/OptionRange.h"
#include "Support/Progress.h"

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

struct JetFitOptions
{
  /// Degree of the fitted polynomial: 2 (a quadric, 6 coefficients) or 3 (10 coefficients,
  /// free of the cubic terms' bias). A vertex with too few neighbours for degree 3 falls back
  /// to degree 2.
  int Degree = 3;
  static constexpr OptionRange<int> DegreeRange{ 2, 3 };
  /// The neighbourhood: the vertices within this many edges of the vertex.
  int Rings = 2;
  static constexpr OptionRange<int> RingsRange{ 1, 20 };
  /// A fit whose design matrix has a larger condition number is rejected (CurvatureValid 0).
  double MaxCondition = 1e6;
  /// Called from the worker threads, one at a time (see ParallelProgress).
  ProgressCallback Progress;
};

/// Which neighbourhood of the vertex the invariants integrate over.
enum class IntegralInvariantDomain
{
  /// The surface patch B_r(p) ∩ S, clipped exactly: an area-weighted least-squares polynomial
  /// over it (PatchDegree) gives the normal and the curvatures. Robust to noise
  /// (the estimator for noisy input), and unbiased on patches the boundary cuts.
  Patch,
  /// The ball neighbourhood V (the thesis' choice): curvatures from the covariance eigenvalues
  /// by the formulas above. Exact and sign-correct, but it recovers κ from eigenvalue differences
  /// of relative size κ r, which noise swamps; vertices whose ball reaches the boundary use the
  /// patch estimate (flag kFallback).
  Ball,
};

struct IntegralInvariantOptions
{
  IntegralInvariantDomain Domain = IntegralInvariantDomain::Patch;
  /// The ball radius in model units; 0: RadiusFactor times the mesh's mean edge length.
  double Radius = 0;
  static constexpr OptionRange<double> RadiusRange{ 0, kNoUpperBound };
  /// The radius in mean edge lengths when Radius is 0. The default suits clean meshes; larger
  /// radii average more noise and blur more detail: see Documentation/curvature.md for how to
  /// choose it for a noise level.
  double RadiusFactor = 3.0;
  static constexpr OptionRange<double> RadiusFactorRange{ 0.5, 1000 };
  /// Degree of the Patch domain's least-squares polynomial, 2 to 4. The curvature comes from
  /// the quadratic terms; higher terms absorb the surface's higher-order shape, which otherwise
  /// biases them: 3 (the default) removes the third-order bias that tilts cut patches; 4 also
  /// the fourth-order bias that grows as r^2, so it allows the large radii noisy input needs
  /// (at a higher variance on small patches).
  int PatchDegree = 3;
  static constexpr OptionRange<int> PatchDegreeRange{ 2, 4 };
  /// Multi-scale (Patch domain): the number of radii tried, Radius (or RadiusFactor) times
  /// ScaleRatio^k for k = 0 .. Scales - 1; each vertex keeps the largest radius whose estimate
  /// agrees with all smaller radii's within ConfidenceFactor standard deviations of their noise,
  /// estimated from the fit's residual (the intersection of confidence intervals rule). Adapts
  /// the scale to noise of unknown level and to the local geometry; costs about twice the
  /// largest radius's fit where noise drives the selection up. 1: the single radius.
  int Scales = 1;
  static constexpr OptionRange<int> ScalesRange{ 1, 32 };
  /// The ratio of consecutive radii (√2).
  double ScaleRatio = 1.4142135623730951;
  static constexpr OptionRange<double> ScaleRatioRange{ 1.01, 10 };
  /// Standard deviations two radii's estimates may differ by and still agree.
  double ConfidenceFactor = 2.0;
  static constexpr OptionRange<double> ConfidenceFactorRange{ 0.1, 100 };
  /// Called from the worker threads, one at a time (see ParallelProgress).
  ProgressCallback Progress;
};

struct CurvatureOptions
{
  CurvatureMethod Method = CurvatureMethod::JetFit;
  JetFitOptions Jet;
  IntegralInvariantOptions Integral;
  /// Iterations of confidence-weighted Laplacian smoothing afterwards (CurvatureSmoothing.h).
  int SmoothingIterations = 0;
  static constexpr OptionRange<int> SmoothingIterationsRange{ 0, 10000 };
  /// Called from the worker threads, one at a time.
  ProgressCallback Progress;
};

} // namespace pqmesh
