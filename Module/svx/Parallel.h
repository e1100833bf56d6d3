/**
 * @file Parallel.h
 * @brief Multi-threaded loops that report progress and can be cancelled from the calling thread.
 */
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>

namespace svx
{

/// Thrown when a progress callback asks to stop.
class Cancelled : public std::runtime_error
{
public:
  Cancelled()
    : std::runtime_error("cancelled")
  {
  }
};

struct TaskOptions
{
  /// Worker threads; 0 uses every core.
  int threads = 0;
  /// Called on the calling thread with the fraction done; returning false cancels.
  std::function<bool(double)> progress;
};

/// Runs work(begin, end) over [0, count) on options.threads threads. Progress is reported
/// between rounds, from the calling thread (VTK observers expect that).
void parallelFor(size_t count, const TaskOptions& options, const std::function<void(size_t, size_t)>& work);

} // namespace svx
