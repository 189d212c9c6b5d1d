// Stage 3's options with their defaults and ranges (no Eigen: the VTK filter and the command
// line take them from here).
#pragma once

#include "Support/OptionRange.h"

namespace pqmesh
{

enum class UmbilicDetection
{
  LineFieldIndex,  ///< the direction field's index per face (default; see above)
  BarycentricSolve ///< the thesis' per-face linear solve (6.4), the reference
};

struct UmbilicOptions
{
  UmbilicDetection Detection = UmbilicDetection::LineFieldIndex;
  /// Largest anisotropy of an isotropic vertex (see Regions above). 0 disables regions.
  double RegionThreshold = 0.02;
  static constexpr OptionRange<double> RegionThresholdRange{ 0, 0.999 };
  /// Smallest area of an umbilic region; 0: automatic, π (2h)² with h the mean edge length (a
  /// disc two edges across: smaller isotropic patches are the neighbourhood of one umbilic).
  double MinimumRegionArea = 0;
  static constexpr OptionRange<double> MinimumRegionAreaRange{ 0, kNoUpperBound };
  /// Wedge–trisector pairs closer than this are cancelled. < 0: automatic, 3 mean edge lengths;
  /// 0: no cancellation.
  double CancellationDistance = -1;
  static constexpr OptionRange<double> CancellationDistanceRange{ -1, kNoUpperBound };
  /// |δ| below this fraction of its largest possible value: not generic (type 0).
  double GenericTolerance = 1e-3;
  static constexpr OptionRange<double> GenericToleranceRange{ 0, 0.999 };
  /// BarycentricSolve: how far outside [0, 1] a barycentric coordinate may be.
  double BarycentricTolerance = 1e-6;
  static constexpr OptionRange<double> BarycentricToleranceRange{ 0, 1 };
  /// BarycentricSolve: the largest accepted residual of the 3×2 least-squares solve, relative to
  /// the face's largest corner deviator (symmetric fields solve exactly, residual 0).
  double ResidualTolerance = 0.05;
  static constexpr OptionRange<double> ResidualToleranceRange{ 0, kNoUpperBound };
  /// κ0's scale (see Regions); 0: CurvatureUnit / bounding-box diagonal.
  double IsotropyScale = 0;
};

} // namespace pqmesh
