/**
 * @file BackendChoice.h
 * @brief Auto, CPU or CUDA: the device backend a renderer casts its rays on. Header only, so
 * that what it offers follows the binary that includes it: a binary linked with SplitVoxel's
 * CUDA library (which defines SVX_HAVE_CUDA) can choose CUDA, any other cannot.
 */
#pragma once

#include "../render/DeviceBackend.h"

#if defined(SVX_HAVE_CUDA)
#include "CudaBackend.h"
#include "CudaDevice.h"
#endif

#include <memory>
#include <stdexcept>
#include <string>

namespace svx
{

enum class Backend : int
{
  Auto = 0, ///< CUDA where a device is present, else the CPU
  Cpu = 1,
  Cuda = 2
};

inline const char* backendName(Backend backend)
{
  return backend == Backend::Cuda ? "cuda" : backend == Backend::Cpu ? "cpu" : "auto";
}

/// Whether this binary was built with the CUDA backend.
inline bool builtWithCuda()
{
#if defined(SVX_HAVE_CUDA)
  return true;
#else
  return false;
#endif
}

/// The device backend for a choice: nullptr for the CPU. Throws std::runtime_error when CUDA is
/// asked for and this build has none, or no device is usable.
inline std::unique_ptr<DeviceBackend> makeBackend(Backend backend)
{
  if (backend == Backend::Cpu)
  {
    return nullptr;
  }
#if defined(SVX_HAVE_CUDA)
  if (backend == Backend::Auto && !cuda::deviceAvailable())
  {
    return nullptr;
  }
  return cuda::makeCudaBackend();
#else
  if (backend == Backend::Cuda)
  {
    throw std::runtime_error("the CUDA backend was asked for, but this build of SplitVoxel has none (nvcc was not "
                             "found when it was built)");
  }
  return nullptr;
#endif
}

} // namespace svx
