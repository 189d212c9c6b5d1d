// The JSON file format of a spherical-harmonic support function (`pqmesh sphere -o R.json`,
// `--sphere sh:R.json`), documented in Documentation/relative.md:
//
//   { "format": "pqmesh-spherical-harmonics", "version": 1,
//     "convention": "real, orthonormal, no Condon-Shortley phase; ...",
//     "degree": L,
//     "coefficients": [h_0^0, h_1^-1, h_1^0, h_1^1, h_2^-2, ...] }
//
// (L + 1)² coefficients in the order of SphericalHarmonicCoefficients (index l(l + 1) + m).
// "convention" is informative; other keys are ignored, so a file may carry notes.
#pragma once

#include "Relative/SphericalHarmonics.h"

#include <istream>
#include <string>

namespace pqmesh
{

/// Throws FileError naming the file and the defect: not JSON, wrong "format" or "version",
/// a degree out of range, the wrong number of coefficients, a coefficient that is not a finite
/// number.
SphericalHarmonicCoefficients ReadSphericalHarmonics(const std::string& path);
/// The same from a stream; `name` stands for the file in the messages.
SphericalHarmonicCoefficients ReadSphericalHarmonics(std::istream& in, const std::string& name);

/// Writes atomically (AtomicFile), every coefficient to full precision. Throws FileError.
void WriteSphericalHarmonics(
  const std::string& path, const SphericalHarmonicCoefficients& coefficients);

} // namespace pqmesh
