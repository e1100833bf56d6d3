#include "CudaDevice.h"

#include <cuda_runtime.h>

namespace svx::cuda
{

bool deviceAvailable(std::string* why)
{
  int count = 0;
  const cudaError_t error = cudaGetDeviceCount(&count);
  if (error != cudaSuccess || count == 0)
  {
    if (why)
    {
      *why = error != cudaSuccess ? cudaGetErrorString(error) : "no CUDA device";
    }
    return false;
  }
  return true;
}

std::string deviceName()
{
  cudaDeviceProp properties{};
  if (!deviceAvailable() || cudaGetDeviceProperties(&properties, 0) != cudaSuccess)
  {
    return {};
  }
  return properties.name;
}

} // namespace svx::cuda
