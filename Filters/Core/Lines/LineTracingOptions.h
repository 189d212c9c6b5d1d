// Stage 4's tracing options with their defaults and ranges (no Eigen: the VTK filter and the
// command line take them from here).
#pragma once

#include "Fields/DomainOptions.h"
#include "Support/Index.h"
#include "Support/OptionRange.h"

namespace pqmesh
{

enum class LineIntegration
{
  RungeKutta,  ///< 4th-order steps inside faces, exact edge crossings (default)
  FaceSegments ///< the thesis' one straight segment per face (reference)
};

enum class InitialSeeds
{
  Separatrices, ///< the umbilics' separatrices; components without umbilics: Anisotropic
  Anisotropic   ///< the most anisotropic vertex of each component
};

struct LineTracingOptions
{
  LineIntegration Integration = LineIntegration::RungeKutta;
  /// Where lines are integrated (see Domain above): Surface, Conformal, or Automatic (in the
  /// plane of the map passed to TraceCurvatureLines, on the surface without one).
  pqmesh::Domain Domain = pqmesh::Domain::Surface;
  /// In the conformal plane: the local error per RK5(4) step, in mean parameter edge lengths.
  double DomainTolerance = 1e-4;
  static constexpr OptionRange<double> DomainToleranceRange{ 1e-12, 0.1 };
  InitialSeeds Initial = InitialSeeds::Separatrices;
  /// ε of 4.23 in model units; 0: automatic, 1e-3 of the bounding-box diagonal.
  double Epsilon = 0;
  static constexpr OptionRange<double> EpsilonRange{ 0, kNoUpperBound };
  /// c of 4.24 (1 / length); 0: automatic, 20 / bounding-box diagonal (flat regions get lines
  /// about 2 sqrt(2 ε / c) = 2% of the diagonal apart with the automatic ε).
  double FlatCurvature = 0;
  static constexpr OptionRange<double> FlatCurvatureRange{ 0, kNoUpperBound };
  /// > 0: a constant spacing in model units instead of 4.23 / 4.24.
  double Spacing = 0;
  static constexpr OptionRange<double> SpacingRange{ 0, kNoUpperBound };
  /// A line stops closer than StopFactor × d to another line of its family.
  double StopFactor = 0.5;
  static constexpr OptionRange<double> StopFactorRange{ 0.01, 1 };
  /// A queued seed is traced only if its distance to its family's lines is at least this
  /// times d.
  double SeedFactor = 0.9;
  /// The fill pass seeds where the nearest line of a family is farther than FillFactor × d.
  /// 0 disables the fill pass.
  double FillFactor = 1.2;
  static constexpr OptionRange<double> FillFactorRange{ 0, kNoUpperBound };
  /// Lines shorter than this times d (at their seed) are removed.
  double MinimumLengthFactor = 2;
  static constexpr OptionRange<double> MinimumLengthFactorRange{ 0, kNoUpperBound };
  /// 0: automatic, 10 bounding-box diagonals.
  double MaximumLength = 0;
  static constexpr OptionRange<double> MaximumLengthRange{ 0, kNoUpperBound };
  /// Lines stop where the anisotropy (k1 − k2) / (|k1| + |k2| + κ0) is below this (κ0 as in
  /// UmbilicOptions: CurvatureUnit / bounding-box diagonal).
  double IsotropyThreshold = 0.01;
  static constexpr OptionRange<double> IsotropyThresholdRange{ 0, 0.999 };
  /// Runge–Kutta step length in mean edge lengths of the face (before the anisotropy scaling).
  double StepFactor = 0.25;
  static constexpr OptionRange<double> StepFactorRange{ 0.01, 1 };
  /// Largest angle (degrees) between the Runge–Kutta stage directions of one step.
  double MaximumTurn = 20;
  /// Which families to trace: 1, 2, or 0 for both.
  int Families = 0;
  static constexpr OptionRange<int> FamiliesRange{ 0, 2 };
  /// At most this many lines (0: no limit): a bound on the work for pathological inputs.
  Index MaximumLines = 0;
  static constexpr OptionRange<int> MaximumLinesRange{ 0, kNoIntUpperBound };
};

} // namespace pqmesh
