// Progress reporting with cancellation, shared by every long-running algorithm.
#pragma once

#include "Error.h"

#include <functional>

namespace pqmesh
{

/// Called with the fraction of the work done, in [0, 1]. Return false to cancel: the algorithm
/// then stops at its next check and throws CancelledError.
using ProgressCallback = std::function<bool(double fraction)>;

/// Reports `fraction` to `callback` (if any) and throws CancelledError when it asks to stop.
inline void ReportProgress(const ProgressCallback& callback, double fraction)
{
  if (callback && !callback(fraction))
  {
    throw CancelledError();
  }
}

} // namespace pqmesh
