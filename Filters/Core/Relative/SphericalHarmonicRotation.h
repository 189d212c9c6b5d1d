// Rotation of real spherical-harmonic expansions (thesis 6.3): a rotation of the sphere maps
// the harmonics of each degree l onto themselves, so the coefficients of degree l are turned by
// a (2l + 1)-square orthogonal matrix D_l. D_1 is the rotation itself (in the order y, z, x of
// Y_1^-1, Y_1^0, Y_1^1); D_l follows from D_1 and D_{l−1} by the recurrences of Ivanic and
// Ruedenberg (J. Phys. Chem. 100, 6342, 1996, with the corrections of 102, 9099, 1998), O(l²)
// per degree, no Wigner d-functions, no trigonometry. Its round-off grows with l for rotations
// that tilt the z axis: the blocks of the 90° turn about x are orthogonal to 1e-11 at degree 60,
// 5e-10 at 80, 7e-8 at 100 (about ×10 per 10 degrees), which is why kMaxDegree is 80. Rotations
// about z stay exact to 2e-14 at any degree.
#pragma once

#include "Relative/SphericalHarmonics.h"

#include <Eigen/Core>

#include <vector>

namespace pqmesh
{

/// The coefficients of the rotated function n ↦ f(Qᵀ n), where `coefficients` are f's: the
/// block-diagonal rotation of real spherical harmonics (degree by degree), built by the
/// recurrences of Ivanic and Ruedenberg (J. Phys. Chem. 100, 1996; 102, 1998). Throws
/// InputError unless Q is a rotation.
SphericalHarmonicCoefficients RotateSphericalHarmonics(
  const SphericalHarmonicCoefficients& coefficients, const Eigen::Matrix3d& rotation);

/// The rotation matrices D_l (2l + 1 square, rows and columns m = −l … l) with
/// h'_l = D_l h_l for the coefficients of n ↦ f(Qᵀ n), for l = 0 … degree.
std::vector<Eigen::MatrixXd> SphericalHarmonicRotationMatrices(
  const Eigen::Matrix3d& rotation, int degree);

} // namespace pqmesh
