#include "CudaBackend.h"

#include "../render/ImageLevels.h"
#include "../render/RayCaster.h"
#include "CudaDevice.h"

#include <cuda_runtime.h>

#include <chrono>
#include <cstring>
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
    cudaGetLastError(); // clear it, so that the next call does not report it again
    throw std::runtime_error(std::string("CUDA: ") + what + ": " + cudaGetErrorString(error));
  }
}

constexpr int BlockX = 16;
constexpr int BlockY = 8;

/// One ray per pixel: the CPU loop's body (castRaysOnCpu, DeviceBackend.cpp).
__global__ void __launch_bounds__(BlockX* BlockY) castRaysKernel(RenderScene scene, PixelRays rays, int width,
  int height, const float* limits, glm::vec4* rgba, float* hitDepth, uint16_t* hitCode, uint8_t* touched)
{
  const int x = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  const int y = static_cast<int>(blockIdx.y * blockDim.y + threadIdx.y);
  if (x >= width || y >= height)
  {
    return;
  }
  const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
  const float limit = limits ? limits[p] : raycast::Infinity;
  // Threads that enter the same leaf all write 1 to its mark.
  const RayResult r = castRay(scene, rays(x, y), limit, touched);
  rgba[p] = glm::vec4(r.color, r.alpha);
  hitDepth[p] = r.hitT;
  hitCode[p] = r.hitCode;
}

/// One grid point's ray, for image-space level of detail.
__device__ ImageSample castSample(
  const RenderScene& scene, const PixelRays& rays, const float* limits, int x, int y, uint8_t* touched)
{
  const size_t p = static_cast<size_t>(y) * static_cast<size_t>(rays.camera.width) + static_cast<size_t>(x);
  const RayResult r = castRay(scene, rays(x, y), limits ? limits[p] : raycast::Infinity, touched);
  return { glm::vec4(r.color, r.alpha), r.hitT, r.hitCode };
}

/// The first grid's rays, one thread per point (ImageLevels.h).
__global__ void __launch_bounds__(BlockX* BlockY) castGridKernel(
  RenderScene scene, PixelRays rays, ImageGrid grid, const float* limits, uint8_t* touched)
{
  const int x = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x) * grid.step;
  const int y = static_cast<int>(blockIdx.y * blockDim.y + threadIdx.y) * grid.step;
  if (x < grid.columns && y < grid.rows)
  {
    grid.at(x, y) = castSample(scene, rays, limits, grid.pixelX(x), grid.pixelY(y), touched);
  }
}

/// One level's points, one thread per point of spacing `half` (those not new at it return).
__global__ void __launch_bounds__(BlockX* BlockY) castLevelKernel(
  RenderScene scene, PixelRays rays, ImageGrid grid, int half, const float* limits, uint8_t* touched)
{
  const int x = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x) * half;
  const int y = static_cast<int>(blockIdx.y * blockDim.y + threadIdx.y) * half;
  if (x < grid.columns && y < grid.rows)
  {
    sampleLevelPoint(grid, half, x, y,
      [&](int px, int py) { return castSample(scene, rays, limits, px, py, touched); });
  }
}

/// The grid's points that are the image's pixels into the image.
__global__ void __launch_bounds__(BlockX* BlockY) gridToImageKernel(
  ImageGrid grid, glm::vec4* rgba, float* hitDepth, uint16_t* hitCode)
{
  const int x = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  const int y = static_cast<int>(blockIdx.y * blockDim.y + threadIdx.y);
  if (x < grid.width && y < grid.height)
  {
    const size_t p = static_cast<size_t>(y) * static_cast<size_t>(grid.width) + static_cast<size_t>(x);
    const ImageSample& s = grid.at(x, y);
    rgba[p] = s.rgba;
    hitDepth[p] = s.hitDepth;
    hitCode[p] = s.hitCode;
  }
}

dim3 gridOver(int columns, int rows)
{
  return dim3((columns + BlockX - 1) / BlockX, (rows + BlockY - 1) / BlockY);
}

/// Device memory that grows (its contents are not kept).
class DeviceBuffer
{
public:
  DeviceBuffer() = default;
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  ~DeviceBuffer() { release(); }
  void reserve(size_t bytes)
  {
    if (bytes > Bytes || !Data)
    {
      release();
      check(cudaMalloc(&Data, bytes ? bytes : 1), "cudaMalloc");
      Bytes = bytes;
    }
  }
  void release()
  {
    if (Data)
    {
      cudaFree(Data);
    }
    Data = nullptr;
    Bytes = 0;
  }
  uint8_t* data() const { return static_cast<uint8_t*>(Data); }

private:
  void* Data = nullptr;
  size_t Bytes = 0;
};

/// Page-locked host memory that grows.
class PinnedBuffer
{
public:
  PinnedBuffer() = default;
  PinnedBuffer(const PinnedBuffer&) = delete;
  PinnedBuffer& operator=(const PinnedBuffer&) = delete;
  ~PinnedBuffer()
  {
    if (Data)
    {
      cudaFreeHost(Data);
    }
  }
  void reserve(size_t bytes)
  {
    if (bytes > Bytes || !Data)
    {
      if (Data)
      {
        cudaFreeHost(Data);
        Data = nullptr;
      }
      const size_t grown = bytes + bytes / 4;
      check(cudaMallocHost(&Data, grown ? grown : 1), "cudaMallocHost");
      Bytes = grown;
    }
  }
  uint8_t* data() const { return static_cast<uint8_t*>(Data); }

private:
  void* Data = nullptr;
  size_t Bytes = 0;
};

class CudaBackend final : public DeviceBackend
{
public:
  CudaBackend()
  {
    std::string why;
    if (!deviceAvailable(&why))
    {
      throw std::runtime_error("no usable CUDA device (" + why + ")");
    }
    check(cudaSetDevice(0), "cudaSetDevice");
    // The per-ray code's frame is about 2 KiB a thread (ptxas -v on sm_90); leave it room. The
    // device reserves this for every thread it can hold (132 SMs x 2048 threads: 1.1 GB at 4 KiB).
    check(cudaDeviceSetLimit(cudaLimitStackSize, 4096), "cudaDeviceSetLimit");
    check(cudaStreamCreateWithFlags(&Stream, cudaStreamNonBlocking), "cudaStreamCreate");
    for (cudaEvent_t& e : Events)
    {
      check(cudaEventCreate(&e), "cudaEventCreate");
    }
  }
  ~CudaBackend() override
  {
    cudaStreamSynchronize(Stream);
    for (cudaEvent_t e : Events)
    {
      cudaEventDestroy(e);
    }
    cudaStreamDestroy(Stream);
  }

  std::string name() const override { return "cuda"; }
  std::string deviceName() const override { return cuda::deviceName(); }
  size_t freeBytes() const override
  {
    size_t free = 0, total = 0;
    check(cudaMemGetInfo(&free, &total), "cudaMemGetInfo");
    return free;
  }
  void allocatePool(size_t bytes) override
  {
    check(cudaStreamSynchronize(Stream), "cudaStreamSynchronize");
    Pool.release();
    Pool.reserve(bytes);
  }
  const uint8_t* pool() const override { return Pool.data(); }
  uint8_t* staging(size_t bytes) override
  {
    // The last frame's copies are done: castRays waited for its stream.
    Staging.reserve(bytes);
    check(cudaEventRecord(Events[0], Stream), "cudaEventRecord");
    UploadStarted = true;
    return Staging.data();
  }
  void copyToPool(size_t stagingOffset, size_t poolOffset, size_t bytes) override
  {
    check(cudaMemcpyAsync(Pool.data() + poolOffset, Staging.data() + stagingOffset, bytes, cudaMemcpyHostToDevice, Stream),
      "cudaMemcpyAsync (brick upload)");
  }
  const void* setTable(Table table, const void* data, size_t bytes) override
  {
    const size_t t = static_cast<size_t>(table);
    if (bytes == 0)
    {
      TablePointers[t] = nullptr;
      return nullptr;
    }
    Tables[t].reserve(bytes);
    // From pageable memory: returns once the bytes are staged, so the caller may reuse them.
    check(cudaMemcpyAsync(Tables[t].data(), data, bytes, cudaMemcpyHostToDevice, Stream), "cudaMemcpyAsync (table)");
    TablePointers[t] = Tables[t].data();
    return TablePointers[t];
  }

  DeviceTimings castRays(
    const RenderScene& scene, const Camera& camera, const ImageSampling& sampling, const RayOutputs& out) override
  {
    DeviceTimings timings;
    const size_t leaves = static_cast<size_t>(scene.leafCount);
    if (!leaves)
    {
      UploadStarted = false;
      return timings; // nothing to draw (and so nothing was uploaded): out stays cleared
    }
    const size_t pixels = static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height);
    const size_t rgbaBytes = pixels * sizeof(glm::vec4);
    const size_t depthBytes = pixels * sizeof(float);
    const size_t codeBytes = pixels * sizeof(uint16_t);
    const size_t outputBytes = rgbaBytes + depthBytes + codeBytes + leaves;
    Output.reserve(outputBytes);
    Download.reserve(outputBytes);
    uint8_t* rgba = Output.data();
    uint8_t* depth = rgba + rgbaBytes;
    uint8_t* code = depth + depthBytes;
    uint8_t* touched = code + codeBytes;
    if (!UploadStarted)
    {
      check(cudaEventRecord(Events[0], Stream), "cudaEventRecord");
    }
    UploadStarted = false;
    check(cudaEventRecord(Events[1], Stream), "cudaEventRecord");
    check(cudaMemsetAsync(touched, 0, leaves, Stream), "cudaMemsetAsync");
    const dim3 block(BlockX, BlockY);
    const float* limits = static_cast<const float*>(TablePointers[static_cast<size_t>(Table::RayLimits)]);
    const int step = sampling.step < 1 ? 1 : (sampling.step > MaxImageStep ? MaxImageStep : sampling.step);
    if (step == 1)
    {
      castRaysKernel<<<gridOver(camera.width, camera.height), block, 0, Stream>>>(scene, PixelRays(camera),
        camera.width, camera.height, limits, reinterpret_cast<glm::vec4*>(rgba), reinterpret_cast<float*>(depth),
        reinterpret_cast<uint16_t*>(code), touched);
      check(cudaGetLastError(), "castRaysKernel launch");
    }
    else
    {
      // Image-space level of detail: the first grid, each level, then the image (ImageLevels.h).
      ImageGrid levels = imageGrid(camera.width, camera.height, step, sampling.threshold);
      Grid.reserve(static_cast<size_t>(levels.columns) * static_cast<size_t>(levels.rows) * sizeof(ImageSample));
      levels.samples = reinterpret_cast<ImageSample*>(Grid.data());
      const PixelRays rays(camera);
      castGridKernel<<<gridOver((levels.columns - 1) / step + 1, (levels.rows - 1) / step + 1), block, 0, Stream>>>(
        scene, rays, levels, limits, touched);
      for (int half = step / 2; half >= 1; half /= 2)
      {
        castLevelKernel<<<gridOver((levels.columns - 1) / half + 1, (levels.rows - 1) / half + 1), block, 0, Stream>>>(
          scene, rays, levels, half, limits, touched);
      }
      gridToImageKernel<<<gridOver(camera.width, camera.height), block, 0, Stream>>>(levels,
        reinterpret_cast<glm::vec4*>(rgba), reinterpret_cast<float*>(depth), reinterpret_cast<uint16_t*>(code));
      check(cudaGetLastError(), "image-space level of detail launch");
    }
    check(cudaEventRecord(Events[2], Stream), "cudaEventRecord");
    check(cudaMemcpyAsync(Download.data(), Output.data(), outputBytes, cudaMemcpyDeviceToHost, Stream),
      "cudaMemcpyAsync (image)");
    check(cudaEventRecord(Events[3], Stream), "cudaEventRecord");
    check(cudaEventSynchronize(Events[3]), "castRaysKernel");
    const auto start = std::chrono::steady_clock::now();
    std::memcpy(out.rgba, Download.data(), rgbaBytes);
    std::memcpy(out.hitDepth, Download.data() + rgbaBytes, depthBytes);
    std::memcpy(out.hitCode, Download.data() + rgbaBytes + depthBytes, codeBytes);
    if (out.touched)
    {
      std::memcpy(out.touched, Download.data() + rgbaBytes + depthBytes + codeBytes, leaves);
    }
    float ms = 0.0f;
    check(cudaEventElapsedTime(&ms, Events[0], Events[1]), "cudaEventElapsedTime");
    timings.uploadMilliseconds = ms;
    check(cudaEventElapsedTime(&ms, Events[1], Events[2]), "cudaEventElapsedTime");
    timings.kernelMilliseconds = ms;
    check(cudaEventElapsedTime(&ms, Events[2], Events[3]), "cudaEventElapsedTime");
    timings.downloadMilliseconds =
      ms + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return timings;
  }

private:
  cudaStream_t Stream = nullptr;
  cudaEvent_t Events[4] = {};
  bool UploadStarted = false; ///< Events[0] marks this frame's first copy
  DeviceBuffer Pool;
  PinnedBuffer Staging;
  DeviceBuffer Tables[static_cast<size_t>(Table::Count)];
  const void* TablePointers[static_cast<size_t>(Table::Count)] = {};
  DeviceBuffer Output;
  DeviceBuffer Grid; ///< image-space level of detail's samples
  PinnedBuffer Download;
};
} // namespace

std::unique_ptr<DeviceBackend> makeCudaBackend()
{
  return std::make_unique<CudaBackend>();
}

double peakBandwidth()
{
  int clockKHz = 0, busBits = 0;
  if (!deviceAvailable() || cudaDeviceGetAttribute(&clockKHz, cudaDevAttrMemoryClockRate, 0) != cudaSuccess ||
    cudaDeviceGetAttribute(&busBits, cudaDevAttrGlobalMemoryBusWidth, 0) != cudaSuccess)
  {
    return 0.0;
  }
  return 2.0 * static_cast<double>(clockKHz) * 1000.0 * static_cast<double>(busBits) / 8.0;
}

} // namespace svx::cuda
