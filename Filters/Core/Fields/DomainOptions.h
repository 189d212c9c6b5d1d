// Where stages 4 and 5 work (pqmesh::Domain), and the conformal map's options, with their
// defaults and ranges (no Eigen: the VTK filters and the command line take them from here).
#pragma once

#include "Support/OptionRange.h"

#include <string>

namespace pqmesh
{

/// Where a stage works: on the mesh's faces or in the conformal parameter plane of a disc. One
/// enum for stage 4 (where lines are integrated) and stage 5 (where the mesh is built).
enum class Domain
{
  Automatic, ///< in the plane when a map is given (or, stage 5, the lines were traced there)
  Surface,   ///< on the mesh's faces
  Conformal  ///< in the conformal plane: the given map, else solved (surfaces that are not a
             ///< disc, and maps that fold, fall back to the surface)
};

/// "auto", "surface", "conformal".
const char* ToString(Domain domain);
/// Parses ToString's names; false for anything else.
bool ParseDomain(const std::string& text, Domain& domain);

struct ConformalParameterizationOptions
{
  /// Spectra's convergence settings: Lanczos basis size, restarts, relative tolerance.
  int KrylovDimension = 20;
  int MaximumIterations = 1000;
  static constexpr OptionRange<int> MaximumIterationsRange{ 1, kNoIntUpperBound };
  double Tolerance = 1e-10;
  static constexpr OptionRange<double> ToleranceRange{ 1e-15, 1e-2 };
};

} // namespace pqmesh
