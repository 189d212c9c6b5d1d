// Parallel loops over mesh elements (TBB), with a settable thread count.
//
// Every pqmesh algorithm that runs in parallel writes per-element results only, so its output
// does not depend on the number of threads or on how the range is split.
#pragma once

#include "Support/Types.h"

#include <functional>

namespace pqmesh
{

/// Runs body(begin, end) over sub-ranges covering [0, n) on the available threads.
void ParallelFor(
  Index n, const std::function<void(Index begin, Index end)>& body, Index grain = 64);

/// Limits the threads ParallelFor uses (process-wide); 0 restores the default (all hardware
/// threads).
void SetThreadCount(int threads);

/// The number of threads ParallelFor may use.
int GetThreadCount();

} // namespace pqmesh
