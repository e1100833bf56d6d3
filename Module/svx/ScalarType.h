/**
 * @file ScalarType.h
 * @brief The scalar types an input volume may have, without depending on VTK's type ids.
 */
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>

namespace svx
{

enum class ScalarType
{
  UInt8,
  Int8,
  UInt16,
  Int16,
  UInt32,
  Int32,
  Float32,
  Float64
};

/// Stable name, as written to stores and JSON ("uint8", "int16", "float32", ...).
const char* scalarTypeName(ScalarType type);
/// Inverse of scalarTypeName; throws std::invalid_argument for an unknown name.
ScalarType scalarTypeFromName(const std::string& name);
bool isIntegerType(ScalarType type);
int scalarTypeBytes(ScalarType type);

/// The ScalarType of a C++ type (a compile-time error for types the core does not take).
template<class T>
constexpr ScalarType scalarTypeOf()
{
  if constexpr (std::is_same_v<T, uint8_t>)
    return ScalarType::UInt8;
  else if constexpr (std::is_same_v<T, int8_t>)
    return ScalarType::Int8;
  else if constexpr (std::is_same_v<T, uint16_t>)
    return ScalarType::UInt16;
  else if constexpr (std::is_same_v<T, int16_t>)
    return ScalarType::Int16;
  else if constexpr (std::is_same_v<T, uint32_t>)
    return ScalarType::UInt32;
  else if constexpr (std::is_same_v<T, int32_t>)
    return ScalarType::Int32;
  else if constexpr (std::is_same_v<T, float>)
    return ScalarType::Float32;
  else
  {
    static_assert(std::is_same_v<T, double>, "unsupported scalar type");
    return ScalarType::Float64;
  }
}

} // namespace svx
