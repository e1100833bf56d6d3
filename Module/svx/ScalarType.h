/**
 * @file ScalarType.h
 * @brief The scalar types an input volume may have, without depending on VTK's type ids.
 */
#pragma once

#include <cstdint>
#include <string>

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

template<class T>
constexpr ScalarType scalarTypeOf();
template<>
constexpr ScalarType scalarTypeOf<uint8_t>()
{
  return ScalarType::UInt8;
}
template<>
constexpr ScalarType scalarTypeOf<int8_t>()
{
  return ScalarType::Int8;
}
template<>
constexpr ScalarType scalarTypeOf<uint16_t>()
{
  return ScalarType::UInt16;
}
template<>
constexpr ScalarType scalarTypeOf<int16_t>()
{
  return ScalarType::Int16;
}
template<>
constexpr ScalarType scalarTypeOf<uint32_t>()
{
  return ScalarType::UInt32;
}
template<>
constexpr ScalarType scalarTypeOf<int32_t>()
{
  return ScalarType::Int32;
}
template<>
constexpr ScalarType scalarTypeOf<float>()
{
  return ScalarType::Float32;
}
template<>
constexpr ScalarType scalarTypeOf<double>()
{
  return ScalarType::Float64;
}

} // namespace svx
