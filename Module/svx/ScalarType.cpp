#include "ScalarType.h"

#include <stdexcept>

namespace svx
{

namespace
{
struct TypeEntry
{
  ScalarType type;
  const char* name;
  int bytes;
  bool integer;
};
constexpr TypeEntry Types[] = {
  { ScalarType::UInt8, "uint8", 1, true },
  { ScalarType::Int8, "int8", 1, true },
  { ScalarType::UInt16, "uint16", 2, true },
  { ScalarType::Int16, "int16", 2, true },
  { ScalarType::UInt32, "uint32", 4, true },
  { ScalarType::Int32, "int32", 4, true },
  { ScalarType::Float32, "float32", 4, false },
  { ScalarType::Float64, "float64", 8, false },
};

const TypeEntry& entry(ScalarType type)
{
  for (const TypeEntry& e : Types)
  {
    if (e.type == type)
    {
      return e;
    }
  }
  throw std::invalid_argument("unknown scalar type");
}
} // namespace

const char* scalarTypeName(ScalarType type)
{
  return entry(type).name;
}

ScalarType scalarTypeFromName(const std::string& name)
{
  for (const TypeEntry& e : Types)
  {
    if (name == e.name)
    {
      return e.type;
    }
  }
  throw std::invalid_argument("unknown scalar type name '" + name + "'");
}

bool isIntegerType(ScalarType type)
{
  return entry(type).integer;
}

int scalarTypeBytes(ScalarType type)
{
  return entry(type).bytes;
}

} // namespace svx
