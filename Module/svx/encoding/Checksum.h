/**
 * @file Checksum.h
 * @brief A 64-bit FNV-1a hash, for telling damaged store rows from intact ones (not a defence
 * against someone who forges them: the readers check every value's range as well).
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace svx
{

class Checksum
{
public:
  Checksum& add(const void* data, size_t bytes)
  {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < bytes; ++i)
    {
      Hash = (Hash ^ p[i]) * 0x100000001b3ull;
    }
    return *this;
  }
  Checksum& add(int64_t value)
  {
    uint8_t bytes[8];
    for (int b = 0; b < 8; ++b)
    {
      bytes[b] = static_cast<uint8_t>(static_cast<uint64_t>(value) >> (8 * b));
    }
    return add(bytes, 8);
  }
  /// Strings with their length, so that ("ab", "c") and ("a", "bc") differ.
  Checksum& add(const std::string& text)
  {
    add(static_cast<int64_t>(text.size()));
    return add(text.data(), text.size());
  }
  /// As SQLite stores it: a signed 64-bit integer.
  int64_t value() const { return static_cast<int64_t>(Hash); }

private:
  uint64_t Hash = 0xcbf29ce484222325ull;
};

} // namespace svx
