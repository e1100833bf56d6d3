// The CUDA tests' main: without a usable device it says why and exits 77, which CTest reports as
// skipped (SKIP_RETURN_CODE); with one it runs every test.
#include "svx/cuda/CudaDevice.h"

#include <gtest/gtest.h>

#include <iostream>

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  std::string why;
  if (!svx::cuda::deviceAvailable(&why))
  {
    std::cout << "skipped: no usable CUDA device (" << why << ")\n";
    return 77;
  }
  std::cout << "[ device   ] " << svx::cuda::deviceName() << "\n";
  return RUN_ALL_TESTS();
}
