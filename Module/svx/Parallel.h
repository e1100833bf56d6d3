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

/// Runs row(y, z) for every x-row of a grid with rowsY x rowsZ rows, in parallel.
template<class Row>
void parallelForRows(int rowsY, int rowsZ, const TaskOptions& options, const Row& row)
{
  const size_t ny = static_cast<size_t>(rowsY);
  parallelFor(ny * static_cast<size_t>(rowsZ), options,
    [&](size_t begin, size_t end)
    {
      for (size_t r = begin; r < end; ++r)
      {
        row(static_cast<int>(r % ny), static_cast<int>(r / ny));
      }
    });
}

} // namespace svx
