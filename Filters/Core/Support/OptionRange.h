// The valid values of an option, written once: each stage's Options struct holds its options'
// defaults and ranges, the Core checks them, and the VTK filters (vtkSetClampMacro) and the
// command line (CLI::Range) take them from there. No Eigen: VTK-wrapped headers include the
// Options headers.
#pragma once

#include "Support/Error.h"

#include <limits>
#include <sstream>
#include <string>

namespace pqmesh
{

/// A closed interval of an option's values (of the option's own type: int or double).
template<class T>
struct OptionRange
{
  T Min;
  T Max;
  constexpr bool Contains(T value) const { return value >= Min && value <= Max; }
};

/// The upper end of ranges without one.
inline constexpr double kNoUpperBound = std::numeric_limits<double>::max();
inline constexpr int kNoIntUpperBound = std::numeric_limits<int>::max();

/// Throws InputError "`what` must be in [min, max] (it is value)" unless `range` holds `value`
/// (NaN never is).
template<class T>
void CheckOption(const char* what, T value, const OptionRange<T>& range)
{
  if (!range.Contains(value))
  {
    std::ostringstream message;
    message << what << " must be in [" << range.Min << ", ";
    if (range.Max == std::numeric_limits<T>::max())
    {
      message << "infinity)";
    }
    else
    {
      message << range.Max << "]";
    }
    message << " (it is " << value << ")";
    throw InputError(message.str());
  }
}

} // namespace pqmesh
