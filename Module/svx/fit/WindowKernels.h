/**
 * @file WindowKernels.h
 * @brief The branch-free passes over a fit window's codes that dominate conversion time,
 * compiled for AVX2 as well as the baseline and picked at load time.
 */
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

namespace svx::kernels
{

struct CodeSummary
{
  uint32_t lowest;
  uint32_t highest;
  uint64_t sum;
};

/// Min, max and sum of the codes.
CodeSummary summarize(const uint16_t* codes, size_t n);

/// How many codes are <= cut, and their sum.
void countAtMost(const uint16_t* codes, size_t n, uint32_t cut, uint32_t& count, uint64_t& sum);

/// Over the codes > cut: their number (w) and the sums of their integer position columns.
glm::ivec4 sumsAbove(
  const uint16_t* codes, const int16_t* xs, const int16_t* ys, const int16_t* zs, size_t n, uint32_t cut);

} // namespace svx::kernels
