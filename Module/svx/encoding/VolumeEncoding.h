/**
 * @file VolumeEncoding.h
 * @brief Turning arrays of data values into value codes and back (see ValueCodec.h).
 */
#pragma once

#include "ValueCodec.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace svx
{

namespace detail
{
template<class T>
constexpr bool HasSmallTable = std::is_integral_v<T> && sizeof(T) <= 2;

template<class T>
size_t tableIndex(T v)
{
  return static_cast<size_t>(static_cast<int64_t>(v) - static_cast<int64_t>(std::numeric_limits<T>::min()));
}

/// Throws std::invalid_argument naming the first NaN or infinity; with the volume's x and y
/// dimensions and the slice values[0] lies in, the message gives the voxel's (x, y, z).
template<class T>
void checkFinite(const T* values, size_t n, int dimX = 0, int dimY = 0, int firstZ = 0)
{
  if constexpr (std::is_floating_point_v<T>)
  {
    for (size_t i = 0; i < n; ++i)
    {
      if (!std::isfinite(values[i]))
      {
        const std::string what = std::isnan(values[i]) ? "a NaN" : "an infinite value";
        if (dimX > 0 && dimY > 0)
        {
          const size_t slice = static_cast<size_t>(dimX) * static_cast<size_t>(dimY);
          throw std::invalid_argument("the volume holds " + what + " at voxel (" + std::to_string(i % dimX) +
            ", " + std::to_string(i % slice / dimX) + ", " + std::to_string(firstZ + i / slice) +
            "); replace such values before converting");
        }
        throw std::invalid_argument("the volume holds " + what + " at index " + std::to_string(i));
      }
    }
  }
}

template<class T>
std::vector<double> distinctValues(const T* values, size_t n)
{
  std::vector<double> out;
  if constexpr (HasSmallTable<T>)
  {
    std::vector<uint8_t> seen(size_t(1) << (8 * sizeof(T)), 0);
    for (size_t i = 0; i < n; ++i)
    {
      seen[tableIndex(values[i])] = 1;
    }
    for (size_t k = 0; k < seen.size(); ++k)
    {
      if (seen[k])
      {
        out.push_back(static_cast<double>(static_cast<int64_t>(k) + std::numeric_limits<T>::min()));
      }
    }
  }
  else
  {
    std::vector<T> copy(values, values + n);
    std::sort(copy.begin(), copy.end());
    copy.erase(std::unique(copy.begin(), copy.end()), copy.end());
    out.assign(copy.begin(), copy.end());
  }
  return out;
}
} // namespace detail

/// The codec of a volume: its label palette, or its intensity range mapping.
template<class T>
ValueCodec makeCodec(VolumeKind kind, const T* values, size_t n)
{
  if (n == 0)
  {
    throw std::invalid_argument("the volume is empty");
  }
  detail::checkFinite(values, n);
  if (kind == VolumeKind::Labels)
  {
    return ValueCodec::forLabels(detail::distinctValues(values, n));
  }
  const auto [lo, hi] = std::minmax_element(values, values + n);
  return ValueCodec::forIntensity(scalarTypeOf<T>(), static_cast<double>(*lo), static_cast<double>(*hi));
}

/// codes[i] = codec.encode(values[i]), with a lookup table for small integer types.
template<class T>
void encodeValues(const T* values, size_t n, const ValueCodec& codec, uint16_t* codes)
{
  if constexpr (detail::HasSmallTable<T>)
  {
    std::vector<uint16_t> table(size_t(1) << (8 * sizeof(T)), 0);
    std::vector<uint8_t> valid(table.size(), codec.kind() == VolumeKind::Intensity);
    for (size_t k = 0; k < table.size(); ++k)
    {
      const double v = static_cast<double>(static_cast<int64_t>(k) + std::numeric_limits<T>::min());
      if (codec.kind() == VolumeKind::Intensity)
      {
        table[k] = codec.encode(v);
      }
    }
    if (codec.kind() == VolumeKind::Labels)
    {
      const std::vector<double>& labels = codec.labelValues();
      for (size_t c = 0; c < labels.size(); ++c)
      {
        const size_t k = detail::tableIndex(static_cast<T>(labels[c]));
        table[k] = static_cast<uint16_t>(c);
        valid[k] = 1;
      }
    }
    for (size_t i = 0; i < n; ++i)
    {
      const size_t k = detail::tableIndex(values[i]);
      if (!valid[k])
      {
        throw std::invalid_argument("value " + std::to_string(values[i]) + " is not in the label palette");
      }
      codes[i] = table[k];
    }
  }
  else
  {
    for (size_t i = 0; i < n; ++i)
    {
      codes[i] = codec.encode(static_cast<double>(values[i]));
    }
  }
}

/// values[i] = codec.decode(codes[i]), cast to T.
template<class T>
void decodeCodes(const uint16_t* codes, size_t n, const ValueCodec& codec, T* values)
{
  std::vector<T> table(static_cast<size_t>(codec.codeCount()));
  for (size_t c = 0; c < table.size(); ++c)
  {
    double v = codec.decode(static_cast<uint16_t>(c));
    if constexpr (std::is_integral_v<T>)
    {
      v = std::round(v);
    }
    table[c] = static_cast<T>(v);
  }
  for (size_t i = 0; i < n; ++i)
  {
    values[i] = table[std::min<size_t>(codes[i], table.size() - 1)];
  }
}

} // namespace svx
