// Greedy mixed-integer rounding of a quadratic energy (Bommes, Zimmer and Kobbelt 2009,
// "Mixed-integer quadrangulation", §5): minimise ½ yᵀ K y − bᵀ y with some unknowns integer,
// by solving the continuous problem, fixing the integer unknown nearest an integer to that
// integer, and solving again, until all are fixed.
//
// The integer unknowns z are few (a seamless map's cones and translations) against the
// continuous ones y_c, so the loop runs on the Schur complement
//     S = K_zz − K_zc K_cc⁻¹ K_cz,  r = b_z − K_zc K_cc⁻¹ b_c,
// a dense k × k system, from one sparse factorisation of K_cc and k back-substitutions: the
// same sequence of fixes and the same result as refactoring the whole system after every fix,
// at the cost of one factorisation. Several unknowns within `BatchDistance` of an integer are
// fixed at once (0 fixes one per solve, the exact greedy order); ties are broken by index, so
// the result is deterministic.
#pragma once

#include "Support/Index.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace pqmesh
{

struct MixedIntegerOptions
{
  /// Round the integer unknowns (false: the continuous minimiser).
  bool Round = true;
  /// Unknowns this close to an integer are fixed in the same step as the nearest one.
  double BatchDistance = 0;
};

struct MixedIntegerResult
{
  Eigen::VectorXd Solution;   ///< the minimiser with the integer unknowns rounded
  Eigen::VectorXd Continuous; ///< the continuous minimiser
  /// ½ yᵀ K y − bᵀ y at each.
  double Energy = 0;
  double ContinuousEnergy = 0;
  /// Solves of the reduced system (rounding steps).
  int Steps = 0;
};

/// Minimises ½ yᵀ K y − bᵀ y (K symmetric positive definite, the lower triangle read) with
/// y_i integer for i in `integers` (distinct, in range). Throws InputError for sizes or indices
/// that do not match, NumericalError when K's continuous block cannot be factorised or the
/// reduced system is singular.
MixedIntegerResult SolveMixedInteger(const Eigen::SparseMatrix<double>& k, const Eigen::VectorXd& b,
  const std::vector<Index>& integers, const MixedIntegerOptions& options = {});

} // namespace pqmesh
