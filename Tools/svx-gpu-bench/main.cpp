// svx-gpu-bench: the CUDA ray caster against the CPU one on the same frames, with the core and
// CUDA only (no VTK, no network), for a GPU machine. It generates a volume (or opens a store),
// renders views on both backends and reports how far the pictures differ, then orbits the
// volume on the GPU at 800x600, 1920x1080 and 3840x2160 and reports ms per frame, uploads,
// the device pool's hit rate, and the bytes the kernel read per second against the device's
// peak bandwidth. The report: JSON on stdout; progress on stderr.
#include "svx/cuda/CudaBackend.h"
#include "svx/cuda/CudaDevice.h"
#include "svx/input/Phantoms.h"
#include "svx/octree/Conversion.h"
#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

/// Semi-transparent shells over the upper 85 % of the codes, bluish to warm (as the tests').
svx::TransferFunctionTable shells(int codes)
{
  svx::TransferFunctionTable table;
  table.resize(codes);
  const int from = codes * 15 / 100;
  for (int c = from; c < codes; ++c)
  {
    const float f = static_cast<float>(c - from) / static_cast<float>(codes - from);
    table.set(static_cast<uint16_t>(c), glm::vec3(f, 0.6f, 1.0f - f), 0.15f * f);
  }
  return table;
}

std::shared_ptr<const svx::VolumeSource> generate(const std::string& what, int size)
{
  const svx::Dims dims(size);
  const auto start = Clock::now();
  const std::vector<uint8_t> values = what == "shapes" ? svx::makeShapesScene(dims) : svx::makeSheppLogan(dims);
  const svx::VolumeKind kind = what == "shapes" ? svx::VolumeKind::Labels : svx::VolumeKind::Intensity;
  auto volume = std::make_shared<svx::SplitVoxelVolume>(svx::buildOctree(values.data(), dims, kind, {}));
  std::cerr << "svx-gpu-bench: " << what << " " << size << "^3 generated and converted in " << secondsSince(start)
            << " s\n";
  return svx::memorySource(volume);
}

/// The k-th of n views orbiting the volume at `distance` times its diagonal.
svx::Camera orbitView(const svx::VolumeInfo& info, int k, int n, int width, int height, float distance = 1.1f)
{
  const glm::vec3 extent = glm::vec3(info.dims) * glm::vec3(info.spacing);
  const glm::vec3 centre = glm::vec3(info.origin) + 0.5f * extent;
  const float a = 6.2831853f * static_cast<float>(k) / static_cast<float>(n);
  const glm::vec3 eye = centre + distance * glm::length(extent) * glm::vec3(std::cos(a), std::sin(a), 0.35f);
  return svx::lookAt(eye, centre, { 0, 0, 1 }, 30.0f, width, height);
}

nlohmann::json parity(svx::Renderer& cpu, svx::Renderer& gpu, const svx::VolumeInfo& info,
  const svx::TransferFunctionTable& tf, const svx::RenderSettings& s, int views, int width, int height)
{
  float largest = 0.0f;
  size_t differing = 0, pixels = 0, codesDiffering = 0;
  for (int k = 0; k < views; ++k)
  {
    const svx::Camera camera = orbitView(info, k, views, width, height);
    const svx::RenderedImage a = cpu.render(camera, tf, s);
    const svx::RenderedImage b = gpu.render(camera, tf, s);
    for (size_t i = 0; i < a.rgba.size(); ++i)
    {
      const glm::vec4 d = glm::abs(a.rgba[i] - b.rgba[i]);
      const float m = std::max(std::max(d.r, d.g), std::max(d.b, d.a));
      largest = std::max(largest, m);
      differing += m > 0.0f ? 1 : 0;
      codesDiffering += a.hitCode[i] != b.hitCode[i] ? 1 : 0;
    }
    pixels += a.rgba.size();
  }
  return { { "size", { width, height } }, { "views", views }, { "largest_difference_255", largest * 255.0f },
    { "pixels_differing", static_cast<double>(differing) / static_cast<double>(pixels) },
    { "hit_codes_differing", static_cast<double>(codesDiffering) / static_cast<double>(pixels) },
    { "within_1_255", largest <= 1.0f / 255.0f } };
}

nlohmann::json orbitSpeed(svx::Renderer& gpu, const svx::VolumeInfo& info, const svx::TransferFunctionTable& tf,
  const svx::RenderSettings& s, int frames, int width, int height, size_t slotBytes, double peak)
{
  // A warm-up frame: the cache and the pool filled for the first view.
  gpu.render(orbitView(info, 0, frames, width, height), tf, s);
  std::vector<double> total, kernel, download, upload, cut, uploaded, readRate;
  size_t used = 0, hit = 0, largestUpload = 0, deviceBudget = 0;
  for (int k = 1; k <= frames; ++k)
  {
    const auto start = Clock::now();
    const svx::RenderedImage image = gpu.render(orbitView(info, k, frames, width, height), tf, s);
    total.push_back(secondsSince(start) * 1000.0);
    kernel.push_back(image.device.kernelMilliseconds);
    download.push_back(image.device.downloadMilliseconds);
    upload.push_back(image.device.uploadMilliseconds);
    cut.push_back(image.cutMilliseconds);
    uploaded.push_back(static_cast<double>(image.bytesUploaded + image.tableBytesUploaded));
    largestUpload = std::max(largestUpload, image.bytesUploaded + image.tableBytesUploaded);
    used += image.deviceBricksUsed;
    hit += image.deviceBricksHit;
    deviceBudget = image.deviceResidentBytes;
    // At least the touched slots' bytes cross from device memory to the kernel once.
    readRate.push_back(static_cast<double>(image.bricksTouched * slotBytes) / (image.device.kernelMilliseconds * 1e-3));
  }
  const double kernelMs = median(kernel);
  return { { "size", { width, height } }, { "frames", frames }, { "frame_ms_median", median(total) },
    { "fps", 1000.0 / median(total) }, { "kernel_ms_median", kernelMs }, { "kernel_fps", 1000.0 / kernelMs },
    { "download_ms_median", median(download) }, { "upload_ms_median", median(upload) },
    { "cut_ms_median", median(cut) }, { "bytes_uploaded_median", median(uploaded) },
    { "bytes_uploaded_max", largestUpload },
    { "upload_max_fraction_of_pool", deviceBudget ? static_cast<double>(largestUpload) / deviceBudget : 0.0 },
    { "device_hit_rate", used ? static_cast<double>(hit) / static_cast<double>(used) : 1.0 },
    { "kernel_read_bytes_per_s_at_least", median(readRate) },
    { "fraction_of_peak_bandwidth_at_least", peak > 0.0 ? median(readRate) / peak : 0.0 } };
}
} // namespace

int main(int argc, char** argv)
{
  CLI::App app{ "svx-gpu-bench: the CUDA ray caster against the CPU one, and its speed on an orbit" };
  std::string generated = "phantom";
  int size = 512;
  std::string store;
  int frames = 36;
  int parityViews = 4;
  double tolerance = 1.0;
  int budget = 4096;
  int deviceBudget = 0;
  bool skipCpu = false;
  bool rehearse = false;
  std::vector<std::string> sizes{ "800x600", "1920x1080", "3840x2160" };
  app.add_option("--generate", generated, "Volume to generate: phantom (intensities) or shapes (labels)")
    ->check(CLI::IsMember({ "phantom", "shapes" }));
  app.add_option("--size", size, "Voxels per axis of the generated volume")->check(CLI::Range(8, 4096));
  app.add_option("--store", store, "A store to open instead");
  app.add_option("--frames", frames, "Frames of the orbit per image size")->check(CLI::Range(2, 100000));
  app.add_option("--parity-views", parityViews, "Views rendered on both backends")->check(CLI::Range(1, 1000));
  app.add_option("--tolerance", tolerance, "Pixel tolerance of the cut")->check(CLI::Range(0.01, 1e6));
  app.add_option("--budget", budget, "MiB of the host brick cache")->check(CLI::Range(1, 1 << 30));
  app.add_option("--device-budget", deviceBudget, "MiB of the device pool (0: half the free memory)")
    ->check(CLI::Range(0, 1 << 30));
  app.add_option("--sizes", sizes, "Image sizes of the orbits, WIDTHxHEIGHT");
  app.add_flag("--no-cpu", skipCpu, "Skip the CPU renders (no parity)");
  app.add_flag("--rehearse", rehearse,
    "Without a GPU: the device's memory in host arrays, rays on the CPU (HostBackend), to try the benchmark");
  CLI11_PARSE(app, argc, argv);

  std::string why;
  if (!rehearse && !svx::cuda::deviceAvailable(&why))
  {
    std::cerr << "svx-gpu-bench: no usable CUDA device (" << why << ")\n";
    return 77;
  }
  try
  {
    const std::shared_ptr<const svx::VolumeSource> volume = store.empty() ? generate(generated, size)
                                                                          : svx::storeSource(store);
    const svx::VolumeInfo& info = volume->info();
    const svx::TransferFunctionTable tf = shells(info.codec.codeCount());
    svx::RenderSettings s;
    s.cut.pixelTolerance = static_cast<float>(tolerance);
    s.memoryBudget = static_cast<size_t>(budget) << 20;
    s.deviceMemoryBudget = static_cast<size_t>(deviceBudget) << 20;
    svx::Renderer gpu(volume,
      rehearse ? std::make_unique<svx::HostBackend>(size_t(8) << 30) : svx::cuda::makeCudaBackend());
    const double peak = rehearse ? 0.0 : svx::cuda::peakBandwidth();
    const bool labels = info.kind() == svx::VolumeKind::Labels;
    const size_t slotBytes = svx::slotLayout(svx::Representation::Split, volume->brickSize(), !labels).bytes;
    nlohmann::json report = { { "device", rehearse ? "host (rehearsal)" : svx::cuda::deviceName() }, { "peak_bandwidth_bytes_per_s", peak },
      { "volume", store.empty() ? generated + " " + std::to_string(size) + "^3" : store },
      { "dims", { info.dims.x, info.dims.y, info.dims.z } }, { "tolerance", tolerance },
      { "slot_bytes", slotBytes } };
    if (!skipCpu)
    {
      svx::Renderer cpu(volume);
      report["parity"] = nlohmann::json::array();
      report["parity"].push_back(parity(cpu, gpu, info, tf, s, parityViews, 800, 600));
      report["parity"].push_back(parity(cpu, gpu, info, tf, s, 1, 1920, 1080));
      std::cerr << "svx-gpu-bench: parity " << report["parity"].dump() << "\n";
    }
    report["orbits"] = nlohmann::json::array();
    for (const std::string& wh : sizes)
    {
      int width = 0, height = 0;
      if (std::sscanf(wh.c_str(), "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
      {
        std::cerr << "svx-gpu-bench: --sizes takes WIDTHxHEIGHT, not " << wh << "\n";
        return 1;
      }
      report["orbits"].push_back(orbitSpeed(gpu, info, tf, s, frames, width, height, slotBytes, peak));
      std::cerr << "svx-gpu-bench: " << report["orbits"].back().dump() << "\n";
    }
    std::cout << report.dump(1) << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "svx-gpu-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
