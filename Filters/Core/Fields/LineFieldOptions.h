// The options of the smooth line fields (SmoothLineField.h) and of their conjugate pair
// (ConjugateLineField.h) with their defaults and ranges (no Eigen: the VTK filters and the
// command line take them from here).
#pragma once

#include "Support/OptionRange.h"

namespace pqmesh
{

struct SmoothLineFieldOptions
{
  /// Weight of the pull towards the guide, in units of 1 / (mean edge length)²; 0: the smoothest
  /// field (the guide is not used).
  double Alignment = 0;
  /// Also pull boundary vertices towards the boundary's tangent, with weight 1 (with Alignment
  /// > 0; on a closed mesh it does nothing).
  bool AlignToBoundary = false;
  /// 2: a line field (z = e^{2iφ}); 4: a cross field (z = e^{4iφ}), whose directions are the
  /// same up to quarter turns: the field an integer-grid map follows (Fields/FrameFieldTopology.h;
  /// its singularities are found there, the Result's are left empty).
  int Symmetry = 2;
  /// Spectra's convergence settings for the smoothest field: Lanczos basis size, restarts and
  /// the relative tolerance of the eigenpair.
  int KrylovDimension = 20;
  int MaximumIterations = 1000;
  double Tolerance = 1e-10;
};

struct ConjugateLineFieldOptions
{
  /// The smooth family's solve; Alignment > 0 (the guide is the field's principal directions).
  SmoothLineFieldOptions Smooth = { /*Alignment=*/0.1 };
  /// The range of Smooth.Alignment here (> 0).
  static constexpr OptionRange<double> AlignmentRange{ 1e-12, kNoUpperBound };
  /// c of the flat blend (1 / length); 0: automatic, 1 / (100 bounding-box diagonals).
  double FlatCurvature = 0;
  /// Pairs closer than this (degrees) are invalid.
  double MinimumAngle = 5;
  /// The field's curvature unit (PrincipalFieldView::CurvatureUnit: 1 classical, R's radius
  /// relative): the guide's weight is |k1 − k2| / (|k1| + |k2| + CurvatureUnit / diagonal), so
  /// nearly flat noise is not followed. With no weight anywhere (a plane) and no boundary pull,
  /// family 1 is the smoothest field.
  double CurvatureUnit = 1;
};

} // namespace pqmesh
