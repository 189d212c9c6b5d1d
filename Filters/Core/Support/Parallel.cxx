#include "Support/Parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <memory>
#include <mutex>

namespace pqmesh
{

namespace
{
std::mutex ControlMutex;
std::unique_ptr<tbb::global_control> Control;
} // namespace

void ParallelFor(Index n, const std::function<void(Index, Index)>& body, Index grain)
{
  if (n <= 0)
  {
    return;
  }
  tbb::parallel_for(tbb::blocked_range<Index>(0, n, std::max<Index>(grain, 1)),
    [&body](const tbb::blocked_range<Index>& range) { body(range.begin(), range.end()); });
}

void SetThreadCount(int threads)
{
  std::lock_guard<std::mutex> lock(ControlMutex);
  Control.reset();
  if (threads > 0)
  {
    Control = std::make_unique<tbb::global_control>(
      tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  }
}

int GetThreadCount()
{
  return static_cast<int>(
    tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

} // namespace pqmesh
