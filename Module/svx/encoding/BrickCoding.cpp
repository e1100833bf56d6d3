#include "BrickCoding.h"

#include "VoxelSplitCode.h"

#define ZSTD_STATIC_LINKING_ONLY // ZSTD_getFrameHeader
#include <zstd.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace svx
{

namespace
{
void putLittleEndian(uint8_t* out, uint32_t value, int bytes)
{
  for (int b = 0; b < bytes; ++b)
  {
    out[b] = static_cast<uint8_t>(value >> (8 * b));
  }
}

uint32_t getLittleEndian(const uint8_t* in, int bytes)
{
  uint32_t value = 0;
  for (int b = 0; b < bytes; ++b)
  {
    value |= static_cast<uint32_t>(in[b]) << (8 * b);
  }
  return value;
}

/// Level 3, with the frame's content checksum, which decompress requires and zstd verifies.
std::vector<uint8_t> compress(const std::vector<uint8_t>& raw)
{
  std::vector<uint8_t> packed(ZSTD_compressBound(raw.size()));
  const std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
  if (!context || ZSTD_isError(ZSTD_CCtx_setParameter(context.get(), ZSTD_c_compressionLevel, 3)) ||
    ZSTD_isError(ZSTD_CCtx_setParameter(context.get(), ZSTD_c_checksumFlag, 1)))
  {
    throw std::runtime_error("zstd compression failed: cannot set up a context");
  }
  const size_t size = ZSTD_compress2(context.get(), packed.data(), packed.size(), raw.data(), raw.size());
  if (ZSTD_isError(size))
  {
    throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(size));
  }
  packed.resize(size);
  packed.shrink_to_fit(); // the bound is about the raw size: callers keep many of these
  return packed;
}

std::vector<uint8_t> decompress(const std::vector<uint8_t>& bytes, size_t rawSize)
{
  ZSTD_frameHeader header{};
  if (ZSTD_getFrameHeader(&header, bytes.data(), bytes.size()) != 0 || header.frameType != ZSTD_frame ||
    header.frameContentSize != rawSize)
  {
    throw std::runtime_error("brick data is corrupted (not a zstd frame of the expected size)");
  }
  if (!header.checksumFlag)
  {
    throw std::runtime_error("brick data is corrupted (its zstd frame has no checksum)");
  }
  std::vector<uint8_t> raw(rawSize);
  const size_t size = ZSTD_decompress(raw.data(), raw.size(), bytes.data(), bytes.size());
  if (ZSTD_isError(size) || size != rawSize)
  {
    throw std::runtime_error(
      std::string("brick data is corrupted (") + (ZSTD_isError(size) ? ZSTD_getErrorName(size) : "wrong size") + ")");
  }
  return raw;
}
} // namespace

std::vector<uint8_t> compressBytes(const std::vector<uint8_t>& raw)
{
  return compress(raw);
}

std::vector<uint8_t> decompressBytes(const std::vector<uint8_t>& frame, size_t maxBytes)
{
  const unsigned long long size = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > maxBytes)
  {
    throw std::runtime_error("data is corrupted (not a zstd frame)");
  }
  return decompress(frame, static_cast<size_t>(size));
}

std::vector<uint8_t> encodeBrick(const std::vector<SplitVoxel>& voxels, int valueBytes)
{
  const size_t n = voxels.size();
  std::vector<uint8_t> codes(n);
  size_t splits = 0;
  bool coded = true;
  for (size_t i = 0; i < n && coded; ++i)
  {
    const std::optional<uint8_t> code = voxel_split::encode(voxels[i]);
    coded = code.has_value();
    codes[i] = code.value_or(0);
    splits += voxels[i].isSplit() ? 1 : 0;
  }
  if (coded)
  {
    // Plane codes, front codes, then back codes of the split voxels only.
    std::vector<uint8_t> raw(n * static_cast<size_t>(1 + valueBytes) + splits * static_cast<size_t>(valueBytes));
    std::copy(codes.begin(), codes.end(), raw.begin());
    uint8_t* fronts = raw.data() + n;
    uint8_t* backs = fronts + static_cast<size_t>(valueBytes) * n;
    for (size_t i = 0; i < n; ++i)
    {
      putLittleEndian(fronts + valueBytes * i, voxels[i].front, valueBytes);
      if (voxels[i].isSplit())
      {
        putLittleEndian(backs, voxels[i].back, valueBytes);
        backs += valueBytes;
      }
    }
    return compress(raw);
  }
  std::vector<uint8_t> raw(n * static_cast<size_t>(4 + 2 * valueBytes));
  uint8_t* planes = raw.data();
  uint8_t* fronts = planes + 4 * n;
  uint8_t* backs = fronts + static_cast<size_t>(valueBytes) * n;
  for (size_t i = 0; i < n; ++i)
  {
    putLittleEndian(planes + 4 * i, voxels[i].plane, 4);
    putLittleEndian(fronts + valueBytes * i, voxels[i].front, valueBytes);
    putLittleEndian(backs + valueBytes * i, voxels[i].back, valueBytes);
  }
  return compress(raw);
}

std::vector<uint8_t> encodeValueBrick(const std::vector<uint16_t>& codes, int valueBytes)
{
  std::vector<uint8_t> raw(codes.size() * static_cast<size_t>(valueBytes));
  for (size_t i = 0; i < codes.size(); ++i)
  {
    putLittleEndian(raw.data() + valueBytes * i, codes[i], valueBytes);
  }
  return compress(raw);
}

std::vector<SplitVoxel> decodeBrick(const std::vector<uint8_t>& bytes, size_t count, int valueBytes)
{
  const size_t wordBytes = count * static_cast<size_t>(4 + 2 * valueBytes);
  const unsigned long long size = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
  std::vector<SplitVoxel> voxels(count);
  if (size == wordBytes)
  {
    const std::vector<uint8_t> raw = decompress(bytes, wordBytes);
    const uint8_t* planes = raw.data();
    const uint8_t* fronts = planes + 4 * count;
    const uint8_t* backs = fronts + static_cast<size_t>(valueBytes) * count;
    for (size_t i = 0; i < count; ++i)
    {
      voxels[i].plane = getLittleEndian(planes + 4 * i, 4);
      voxels[i].front = static_cast<uint16_t>(getLittleEndian(fronts + valueBytes * i, valueBytes));
      voxels[i].back = static_cast<uint16_t>(getLittleEndian(backs + valueBytes * i, valueBytes));
    }
    return voxels;
  }
  // Plane codes (VoxelSplitCode.h): a smaller frame, whose size its codes give.
  const size_t smallest = count * static_cast<size_t>(1 + valueBytes);
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size < smallest ||
    size > smallest + count * static_cast<size_t>(valueBytes))
  {
    throw std::runtime_error("brick data is corrupted (not a zstd frame of the expected size)");
  }
  const std::vector<uint8_t> raw = decompress(bytes, static_cast<size_t>(size));
  const std::array<uint32_t, voxel_split::CodeCount>& words = voxel_split::codeWords();
  size_t splits = 0;
  for (size_t i = 0; i < count; ++i)
  {
    if (raw[i] >= voxel_split::CodeCount)
    {
      throw std::runtime_error("brick data is corrupted (a plane code out of range)");
    }
    voxels[i].plane = words[raw[i]];
    splits += raw[i] >= voxel_split::FirstSplitCode ? 1 : 0;
  }
  if (raw.size() != smallest + splits * static_cast<size_t>(valueBytes))
  {
    throw std::runtime_error("brick data is corrupted (its size does not match its plane codes)");
  }
  const uint8_t* fronts = raw.data() + count;
  const uint8_t* backs = fronts + static_cast<size_t>(valueBytes) * count;
  for (size_t i = 0; i < count; ++i)
  {
    voxels[i].front = static_cast<uint16_t>(getLittleEndian(fronts + valueBytes * i, valueBytes));
    voxels[i].back = voxels[i].front;
    if (raw[i] >= voxel_split::FirstSplitCode)
    {
      voxels[i].back = static_cast<uint16_t>(getLittleEndian(backs, valueBytes));
      backs += valueBytes;
      if (voxels[i].back == voxels[i].front)
      {
        throw std::runtime_error("brick data is corrupted (a split voxel with one value)");
      }
    }
  }
  return voxels;
}

std::vector<uint16_t> decodeValueBrick(const std::vector<uint8_t>& bytes, size_t count, int valueBytes)
{
  const std::vector<uint8_t> raw = decompress(bytes, count * static_cast<size_t>(valueBytes));
  std::vector<uint16_t> codes(count);
  for (size_t i = 0; i < count; ++i)
  {
    codes[i] = static_cast<uint16_t>(getLittleEndian(raw.data() + valueBytes * i, valueBytes));
  }
  return codes;
}

} // namespace svx
