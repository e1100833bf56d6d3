/**
 * @file ValueLevel.h
 * @brief One level of a nearest or trilinear pyramid: one value code per cell.
 */
#pragma once

#include "../Volume.h"

#include <cstdint>
#include <vector>

namespace svx
{

struct ValueLevel
{
  int level = 0;
  Dims dims{ 0 };
  std::vector<uint16_t> codes;

  VolumeView<uint16_t> view() const { return { codes.data(), dims }; }
};

} // namespace svx
