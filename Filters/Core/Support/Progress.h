// Progress reporting with cancellation, shared by every long-running algorithm.
#pragma once

#include "Support/Error.h"

#include <atomic>
#include <functional>
#include <mutex>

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

/// `callback` for a part of the work that spans [offset, offset + scale] of the whole: reports
/// offset + scale × fraction (an empty callback stays empty).
inline ProgressCallback SubProgress(const ProgressCallback& callback, double offset, double scale)
{
  if (!callback)
  {
    return {};
  }
  return [callback, offset, scale](double fraction) { return callback(offset + scale * fraction); };
}

/// Progress of a parallel loop over `total` items: workers call Advance() as they finish chunks;
/// the callback is called at most once per per-cent, never concurrently, from whichever thread
/// crosses the step. Once it asks to stop, Cancelled() is true (the loop should end early) and
/// Finish() throws CancelledError.
class ParallelProgress
{
public:
  ParallelProgress(const ProgressCallback& callback, std::size_t total)
    : Callback(callback)
    , Total(total > 0 ? total : 1)
  {
  }

  void Advance(std::size_t count)
  {
    const std::size_t done = Done += count;
    if (!Callback)
    {
      return;
    }
    const int percent = static_cast<int>(100 * done / Total);
    if (percent <= Reported.load())
    {
      return;
    }
    std::lock_guard<std::mutex> lock(Mutex);
    if (percent > Reported.load())
    {
      Reported = percent;
      if (!Callback(static_cast<double>(done) / static_cast<double>(Total)))
      {
        Stop = true;
      }
    }
  }

  bool Cancelled() const { return Stop.load(); }

  void Finish() const
  {
    if (Stop)
    {
      throw CancelledError();
    }
  }

private:
  const ProgressCallback& Callback;
  const std::size_t Total;
  std::atomic<std::size_t> Done{ 0 };
  std::atomic<int> Reported{ -1 };
  std::atomic<bool> Stop{ false };
  std::mutex Mutex;
};

} // namespace pqmesh
