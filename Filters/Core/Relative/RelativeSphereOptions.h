// The limits of the relative sphere's representations (no Eigen: the VTK filters and the
// command line take them from here).
#pragma once

namespace pqmesh
{

/// The highest degree of a spherical-harmonic R (a fit, or coefficients read from a file).
inline constexpr int kMaxSphericalHarmonicDegree = 80;

/// The highest degree of a prescribed R: the optimisation's cost grows about as L⁴ (measured for
/// two points: degree 3 0.2 s, 6 1.6 s, 10 7.5 s, 12 8.2 s).
inline constexpr int kMaxPrescribedDegree = 12;

} // namespace pqmesh
