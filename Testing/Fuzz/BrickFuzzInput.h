/**
 * @file BrickFuzzInput.h
 * @brief The input of svxFuzzBrickDecoder, which svxMakeFuzzSeeds writes too: a 4-byte prefix
 * saying what brick to expect (byte 0, bit 0: 1 or 2 value bytes; bytes 1 to 3: the cell count,
 * little-endian, taken modulo MaxBrickCells + 1), then the bytes to decode.
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace svx::fuzz
{

/// A brick of the largest brick size, 64: the decoders are not asked for more cells than that.
constexpr size_t MaxBrickCells = 64 * 64 * 64;
constexpr size_t BrickPrefixBytes = 4;

struct BrickInput
{
  size_t count = 0;
  int valueBytes = 1;
  std::vector<uint8_t> bytes;
};

/// Nothing when the input is shorter than the prefix.
inline std::optional<BrickInput> parseBrickInput(const uint8_t* data, size_t size)
{
  if (size < BrickPrefixBytes)
  {
    return std::nullopt;
  }
  BrickInput input;
  input.valueBytes = 1 + (data[0] & 1);
  const size_t count =
    static_cast<size_t>(data[1]) | static_cast<size_t>(data[2]) << 8 | static_cast<size_t>(data[3]) << 16;
  input.count = count % (MaxBrickCells + 1);
  input.bytes.assign(data + BrickPrefixBytes, data + size);
  return input;
}

/// The input that asks for a brick of `count` cells of `valueBytes` bytes in `frame`.
inline std::vector<uint8_t> makeBrickInput(size_t count, int valueBytes, const std::vector<uint8_t>& frame)
{
  std::vector<uint8_t> input = { static_cast<uint8_t>(valueBytes - 1), static_cast<uint8_t>(count),
    static_cast<uint8_t>(count >> 8), static_cast<uint8_t>(count >> 16) };
  input.insert(input.end(), frame.begin(), frame.end());
  return input;
}

} // namespace svx::fuzz
