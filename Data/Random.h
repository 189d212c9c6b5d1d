// Reproducible random numbers: the same values on every platform and standard library.
//
// std::mt19937_64 is specified bit for bit by the standard, but std::uniform_real_distribution
// and std::normal_distribution are not, so meshes made with them would differ between libstdc++
// and libc++. These helpers turn the generator's raw output into numbers themselves.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace pqmesh
{

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : Engine(seed)
  {
  }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Engine() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double Uniform(double a, double b) { return a + (b - a) * Uniform(); }
  /// Standard normal (Box–Muller).
  double Normal()
  {
    const double u = 1.0 - Uniform(); // in (0, 1]
    const double v = Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }

private:
  std::mt19937_64 Engine;
};

} // namespace pqmesh
