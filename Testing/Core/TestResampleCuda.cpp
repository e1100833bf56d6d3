// The CUDA resampler gives exactly the CPU result (run where a CUDA device is usable,
// CudaTestMain.cpp).
#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/resample/Resample.h"
#include "svx/cuda/ResampleCuda.h"

#include <gtest/gtest.h>

TEST(ResampleCuda, MatchesTheCpuPath)
{
  const svx::Dims dims(70, 61, 53);
  const std::vector<uint8_t> phantom = svx::makeSheppLogan(dims);
  const svx::SplitVoxelVolume volume = svx::buildOctree(phantom.data(), dims, svx::VolumeKind::Intensity, {});
  for (int rate : { 1, 2, 3 })
  {
    const size_t n = svx::voxelCount(svx::resampledDims(dims, rate));
    std::vector<uint16_t> cpu(n), gpu(n, 0xFFFF);
    svx::resampleLevel(volume.levels[0], dims, rate, cpu.data());
    svx::cuda::resampleLevel(volume.levels[0], dims, rate, gpu.data());
    EXPECT_EQ(cpu, gpu) << "rate " << rate;
  }
}
