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
  JetFit,             ///< most accurate on clean meshes (JetFitCurvature.h)
  FaceTensors,        ///< fastest, least accurate (FaceTensorCurvature.h)
  IntegralInvariants, ///< for noisy input (IntegralInvariantCurvature.h)
  /// The default: the surface's noise level is estimated (NoiseEstimation.h) and chooses: the
  /// jet on clean input, the quartic integral invariants at a radius that grows with the noise
  /// on noisy input (ChooseCurvatureOptions in CurvatureEstimation.h).
  Automatic,
};

/// "jet", "face", "ii", "auto".
const char* ToString(CurvatureMethod method);
/// Parses "jet", "face", "ii" or "auto"; false for anything else.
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
  /// Degree of the fit the frame (normal and principal directions) comes from, over the same
  /// patch (its normal equations are the leading block of the patch fit's: one small solve);
  /// 0: PatchDegree's. The curvatures stay PatchDegree's. A lower degree has a much smaller
  /// variance in the directions and a bias (from the surface's fourth-order terms) mostly in
  /// the curvatures' size: on noisy input the cubic frame with quartic curvatures has the
  /// quartic's curvatures and better directions than either alone (Documentation/curvature.md).
  int FrameDegree = 0;
  static constexpr OptionRange<int> FrameDegreeRange{ 0, 4 };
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
  CurvatureMethod Method = CurvatureMethod::Automatic;
  JetFitOptions Jet;
  IntegralInvariantOptions Integral;
  /// Iterations of confidence-weighted Laplacian smoothing afterwards (CurvatureSmoothing.h).
  /// Automatic on noisy input: 2 when this is 0.
  int SmoothingIterations = 0;
  static constexpr OptionRange<int> SmoothingIterationsRange{ 0, 10000 };
  /// Called from the worker threads, one at a time.
  ProgressCallback Progress;
};

/// Below this noise level (in mean edge lengths) the input counts as clean: the 2-ring jet is
/// the most accurate estimator there (at 0.002h noise it is already 5× worse than the quartic
/// integral invariants, Documentation/curvature.md); clean meshes measure below 2e-4.
inline constexpr double kCleanNoiseLevel = 1e-3;

/// The integral-invariant radius, in mean edge lengths, Automatic uses at noise level `level`
/// (> kCleanNoiseLevel): 13 (level / 0.1)^(1/6), within [6, 16]. The noise's share of a
/// quartic fit's error falls as σh/r³ and the fit's bias grows as r³ (Documentation/curvature.md):
/// their balance moves as σ^(1/6); 13h is the measured best at 0.1h. (EstimateCurvature then
/// shrinks it where the surface needs a smaller one, see kResolvedResidualRatio.)
double AutomaticRadiusFactor(double level);

/// Automatic's smallest integral-invariant radius, in mean edge lengths.
inline constexpr double kMinAutomaticRadiusFactor = 6;
/// Automatic checks its radius on this many vertices: the quartic fitted over the ball must
/// leave a median residual of at most kResolvedResidualRatio times the estimated noise (noise
/// alone leaves 1.0–1.1 times it on the test surfaces; a surface the quartic cannot follow at
/// that radius leaves more); else the radius shrinks by 0.85 down to
/// kMinAutomaticRadiusFactor, and below it the jet runs (CurvatureChoiceReason::Unresolved).
inline constexpr int kResolutionSamples = 500;
inline constexpr double kResolvedResidualRatio = 1.25;

/// The options Automatic starts from at noise level `level` (in mean edge lengths): `requested`
/// with Method JetFit on clean input (level < kCleanNoiseLevel), else Method
/// IntegralInvariants on the patch domain, PatchDegree 4 with the cubic's frame (FrameDegree
/// 3), RadiusFactor AutomaticRadiusFactor(level), one scale, and 2 smoothing iterations unless
/// `requested` asks for some. `requested` with another method comes back unchanged.
CurvatureOptions ChooseCurvatureOptions(const CurvatureOptions& requested, double level);

} // namespace pqmesh
