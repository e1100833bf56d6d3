#include "WindowKernels.h"

#include <algorithm>

// One binary for every x86-64 machine, with the AVX2 version where the CPU has it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SVX_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SVX_VECTOR_CLONES
#endif

namespace svx::kernels
{

namespace
{
/// 32-bit accumulators vectorise best; chunks of 65536 codes keep their sums in range.
constexpr size_t Chunk = 65536;
} // namespace

SVX_VECTOR_CLONES CodeSummary summarize(const uint16_t* codes, size_t n)
{
  CodeSummary s{ 0xFFFF, 0, 0 };
  for (size_t begin = 0; begin < n; begin += Chunk)
  {
    const size_t end = std::min(n, begin + Chunk);
    uint32_t lo = 0xFFFF, hi = 0, sum = 0;
    for (size_t i = begin; i < end; ++i)
    {
      const uint32_t c = codes[i];
      lo = std::min(lo, c);
      hi = std::max(hi, c);
      sum += c;
    }
    s.lowest = std::min(s.lowest, lo);
    s.highest = std::max(s.highest, hi);
    s.sum += sum;
  }
  return s;
}

SVX_VECTOR_CLONES void countAtMost(const uint16_t* codes, size_t n, uint32_t cut, uint32_t& count, uint64_t& sum)
{
  count = 0;
  sum = 0;
  for (size_t begin = 0; begin < n; begin += Chunk)
  {
    const size_t end = std::min(n, begin + Chunk);
    uint32_t chunkCount = 0, chunkSum = 0;
    for (size_t i = begin; i < end; ++i)
    {
      const uint32_t c = codes[i];
      const uint32_t isLow = c <= cut ? 1u : 0u;
      chunkCount += isLow;
      chunkSum += isLow * c;
    }
    count += chunkCount;
    sum += chunkSum;
  }
}

SVX_VECTOR_CLONES glm::ivec4 sumsAbove(
  const uint16_t* codes, const int16_t* xs, const int16_t* ys, const int16_t* zs, size_t n, uint32_t cut)
{
  int32_t w = 0, x = 0, y = 0, z = 0;
  for (size_t i = 0; i < n; ++i)
  {
    const int32_t isHigh = codes[i] > cut ? 1 : 0;
    w += isHigh;
    x += isHigh * xs[i];
    y += isHigh * ys[i];
    z += isHigh * zs[i];
  }
  return { x, y, z, w };
}

} // namespace svx::kernels
