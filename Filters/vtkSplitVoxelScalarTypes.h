/**
 * @file vtkSplitVoxelScalarTypes.h
 * @brief VTK scalar type ids to and from svx::ScalarType, and dispatch on them.
 */
#ifndef vtkSplitVoxelScalarTypes_h
#define vtkSplitVoxelScalarTypes_h

#include "svx/ScalarType.h"

#include "vtkType.h"

#include <cstdint>
#include <optional>

namespace vtkSplitVoxelScalarTypes
{

/// The svx type of a VTK scalar type id; empty for types the core does not take (64-bit ints, ...).
inline std::optional<svx::ScalarType> FromVTK(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return svx::ScalarType::UInt8;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return svx::ScalarType::Int8;
    case VTK_UNSIGNED_SHORT:
      return svx::ScalarType::UInt16;
    case VTK_SHORT:
      return svx::ScalarType::Int16;
    case VTK_UNSIGNED_INT:
      return svx::ScalarType::UInt32;
    case VTK_INT:
      return svx::ScalarType::Int32;
    case VTK_FLOAT:
      return svx::ScalarType::Float32;
    case VTK_DOUBLE:
      return svx::ScalarType::Float64;
    default:
      return std::nullopt;
  }
}

inline int ToVTK(svx::ScalarType type)
{
  switch (type)
  {
    case svx::ScalarType::UInt8:
      return VTK_UNSIGNED_CHAR;
    case svx::ScalarType::Int8:
      return VTK_SIGNED_CHAR;
    case svx::ScalarType::UInt16:
      return VTK_UNSIGNED_SHORT;
    case svx::ScalarType::Int16:
      return VTK_SHORT;
    case svx::ScalarType::UInt32:
      return VTK_UNSIGNED_INT;
    case svx::ScalarType::Int32:
      return VTK_INT;
    case svx::ScalarType::Float32:
      return VTK_FLOAT;
    case svx::ScalarType::Float64:
      return VTK_DOUBLE;
  }
  return VTK_VOID;
}

/// Calls f(T()) with T the C++ type of a VTK scalar type id the core takes; false otherwise.
template <class F>
bool Dispatch(int vtkType, F&& f)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      f(uint8_t());
      return true;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      f(int8_t());
      return true;
    case VTK_UNSIGNED_SHORT:
      f(uint16_t());
      return true;
    case VTK_SHORT:
      f(int16_t());
      return true;
    case VTK_UNSIGNED_INT:
      f(uint32_t());
      return true;
    case VTK_INT:
      f(int32_t());
      return true;
    case VTK_FLOAT:
      f(float());
      return true;
    case VTK_DOUBLE:
      f(double());
      return true;
    default:
      return false;
  }
}

} // namespace vtkSplitVoxelScalarTypes

#endif
