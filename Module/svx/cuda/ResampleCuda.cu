#include "ResampleCuda.h"

#include "../resample/Resample.h"
#include "../resample/ResampleKernel.h"

#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace svx::cuda
{

namespace
{
void check(cudaError_t error, const char* what)
{
  if (error != cudaSuccess)
  {
    throw std::runtime_error(std::string("CUDA ") + what + ": " + cudaGetErrorString(error));
  }
}

/// Device buffer freed on scope exit, so that a failure midway leaks nothing.
template<class T>
struct DeviceBuffer
{
  T* data = nullptr;
  explicit DeviceBuffer(size_t count) { check(cudaMalloc(&data, count * sizeof(T) + 1), "allocation"); }
  ~DeviceBuffer() { cudaFree(data); }
};

__global__ void resampleKernel(LevelView view, int rate, Dims outDims, uint16_t* out)
{
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  const int z = blockIdx.z;
  if (x < outDims.x && y < outDims.y)
  {
    out[linearIndex(outDims, x, y, z)] = resampleAt(view, rate, x, y, z);
  }
}
} // namespace

void resampleLevel(const SplitVoxelLevel& level, const Dims& volumeDims, int rate, uint16_t* out)
{
  if (rate < 1)
  {
    throw std::invalid_argument("the sampling rate must be at least 1, got " + std::to_string(rate));
  }
  const Dims outDims = resampledDims(volumeDims, rate);
  const size_t outCount = voxelCount(outDims);
  DeviceBuffer<SplitVoxel> voxels(level.voxels.size());
  DeviceBuffer<uint16_t> samples(outCount);
  check(cudaMemcpy(voxels.data, level.voxels.data(), level.voxels.size() * sizeof(SplitVoxel), cudaMemcpyHostToDevice),
    "upload");
  LevelView view = level.view();
  view.voxels = voxels.data;
  const dim3 threads(32, 8, 1);
  const dim3 blocks((outDims.x + 31) / 32, (outDims.y + 7) / 8, outDims.z);
  resampleKernel<<<blocks, threads>>>(view, rate, outDims, samples.data);
  check(cudaGetLastError(), "kernel launch");
  check(cudaMemcpy(out, samples.data, outCount * sizeof(uint16_t), cudaMemcpyDeviceToHost), "download");
}

} // namespace svx::cuda
