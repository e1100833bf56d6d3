/**
 * @file vtkSplitVoxelScalarTypes.h
 * @brief Dispatch on VTK scalar type ids to the C++ types the core takes, and back.
 */
#ifndef vtkSplitVoxelScalarTypes_h
#define vtkSplitVoxelScalarTypes_h

#include "svx/ScalarType.h"

#include "vtkType.h"

#include <cstdint>

namespace vtkSplitVoxelScalarTypes
{

/// Calls f(T()) with T the C++ type of a VTK scalar type id the core takes; false otherwise.
template<class F>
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

/// The VTK scalar type id of an svx type.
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

} // namespace vtkSplitVoxelScalarTypes

#endif
