#include "Parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace svx
{

void parallelFor(size_t count, const TaskOptions& options, const std::function<void(size_t, size_t)>& work)
{
  if (count == 0)
  {
    return;
  }
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  const size_t rounds = options.progress ? std::min<size_t>(count, 50) : 1;
  for (size_t r = 0; r < rounds; ++r)
  {
    const size_t begin = count * r / rounds;
    const size_t end = count * (r + 1) / rounds;
    arena.execute(
      [&]
      {
        tbb::parallel_for(tbb::blocked_range<size_t>(begin, end),
          [&](const tbb::blocked_range<size_t>& range) { work(range.begin(), range.end()); });
      });
    if (options.progress && !options.progress(static_cast<double>(r + 1) / static_cast<double>(rounds)))
    {
      throw Cancelled();
    }
  }
}

} // namespace svx
