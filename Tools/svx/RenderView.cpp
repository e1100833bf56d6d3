#include "RenderView.h"

#include "Commands.h"
#include "ImageFiles.h"
#include "TransferFunctionFile.h"
#include "VolumeFiles.h"

#include "svx/cuda/BackendChoice.h"
#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"
#include "svx/store/Store.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSplitVoxelCamera.h"
#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelTransferFunction.h"

#include <sys/resource.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{

/// A store as it is; a volume converted in memory (with the pyramids when a baseline mode
/// needs them).
std::shared_ptr<const svx::VolumeSource> openInput(const RenderRequest& args, bool baselines)
{
  if (svx::isStorePath(args.input))
  {
    try
    {
      return svx::storeSource(args.input);
    }
    catch (const svx::StoreError& e)
    {
      throw CommandError{ e.what() };
    }
  }
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputConnection(openVolume(args.input, args.grid)->GetOutputPort());
  converter->SetKind(args.kind == "labels" ? vtkSplitVoxelConverter::LABELS : vtkSplitVoxelConverter::INTENSITY);
  converter->SetBaselines(baselines);
  converter->SetNumberOfThreads(args.threads);
  converter->Update();
  throwIfVtkFailed("cannot convert " + args.input);
  return converter->GetOutput()->GetVolumeSource();
}

/// As vtkRenderer::ResetCamera leaves it for the volume's bounds, looking down -Z with +Y up,
/// then Azimuth, Elevation, OrthogonalizeViewUp and Zoom.
vtkSmartPointer<vtkCamera> initialCamera(const svx::VolumeInfo& info, int width, int height, const RenderRequest& a)
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  const glm::dvec3 hi = info.origin + glm::dvec3(info.dims - 1) * info.spacing;
  double bounds[6] = { info.origin.x, hi.x, info.origin.y, hi.y, info.origin.z, hi.z };
  renderer->ResetCamera(bounds);
  camera->Azimuth(a.azimuth);
  camera->Elevation(a.elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(a.zoom);
  return vtkSmartPointer<vtkCamera>(camera);
}

/// The most memory the process has held (its peak resident set).
size_t peakResidentBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<size_t>(usage.ru_maxrss) * 1024;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

} // namespace

nlohmann::json renderToFiles(const RenderRequest& args)
{
  const int width = args.width;
  const int height = args.height;
  const svx::RenderMode mode = args.mode == "nearest" ? svx::RenderMode::Nearest
    : args.mode == "linear"                           ? svx::RenderMode::Linear
                                                      : svx::RenderMode::Split;
  if (args.level == 0 && mode == svx::RenderMode::Split)
  {
    throw CommandError{ "level 0 is the input itself: it exists for --mode nearest and linear only" };
  }
  const auto opened = std::chrono::steady_clock::now();
  const std::shared_ptr<const svx::VolumeSource> volume = openInput(args, mode != svx::RenderMode::Split);
  const svx::VolumeInfo& info = volume->info();
  const svx::Representation representation = mode == svx::RenderMode::Nearest ? svx::Representation::Nearest
    : mode == svx::RenderMode::Linear                                         ? svx::Representation::Linear
                                                                              : svx::Representation::Split;
  if (!volume->find(representation, 0) && !volume->find(representation, volume->splitLevels().front()))
  {
    throw CommandError{ args.input + " has no " + args.mode + " pyramid (convert it with --baselines)" };
  }
  const svx::OctreeIndex octree(*volume, representation);
  const auto [low, high] = octree.subtreeRange(octree.coarsestLevel(), svx::Dims(0));
  const vtkSmartPointer<vtkVolumeProperty> property =
    loadTransferFunction(args.transferFunction, info, { info.codec.decode(low), info.codec.decode(high) });
  vtkNew<vtkSplitVoxelTransferFunction> transfer;
  transfer->Sample(property, info.codec);
  if (!args.saveTransferFunction.empty())
  {
    std::ofstream out(args.saveTransferFunction);
    out << transferFunctionJson(property, info).dump(1) << "\n";
    if (!out)
    {
      throw CommandError{ "cannot write " + args.saveTransferFunction };
    }
  }

  svx::RenderSettings settings;
  settings.mode = mode;
  settings.blend = args.blend == "maximum" ? svx::BlendMode::Maximum
    : args.blend == "minimum"              ? svx::BlendMode::Minimum
    : args.blend == "average"              ? svx::BlendMode::Average
    : args.blend == "additive"             ? svx::BlendMode::Additive
                                           : svx::BlendMode::Composite;
  settings.cut.pixelTolerance = static_cast<float>(args.tolerance);
  settings.cut.forcedLevel = args.level;
  settings.cut.inputLevel = args.inputLevel;
  settings.shading = vtkSplitVoxelTransferFunction::GetShading(property);
  settings.reconstruction.split =
    args.reconstruction == "constant" ? svx::SplitReconstruction::Constant : svx::SplitReconstruction::Smooth;
  settings.reconstruction.shading = args.shading == "paper" ? svx::SplitShading::Paper
    : args.shading == "planes"                              ? svx::SplitShading::Planes
                                                            : svx::SplitShading::Gradient;
  settings.reconstruction.samplesPerCell = static_cast<float>(args.samplesPerCell);
  settings.imageStep = args.imageStep;
  settings.imageThreshold = static_cast<float>(args.imageThreshold);
  settings.reconstruction.edgeWidth = static_cast<float>(args.edgeWidth);
  settings.shading.fullShadingGradient =
    args.fullShadingGradient < 0.0 ? -1.0f : static_cast<float>(info.codec.toCodeUnits(args.fullShadingGradient));
  settings.task.threads = args.threads;
  settings.memoryBudget = static_cast<size_t>(args.budget) << 20;
  settings.waitForBricks = !args.progressive;
  settings.deviceMemoryBudget = static_cast<size_t>(args.deviceBudget) << 20;
  const svx::Backend backend = args.backend == "cuda" ? svx::Backend::Cuda
    : args.backend == "cpu"                           ? svx::Backend::Cpu
                                                      : svx::Backend::Auto;
  std::unique_ptr<svx::DeviceBackend> device;
  try
  {
    device = svx::makeBackend(backend);
  }
  catch (const std::runtime_error& e)
  {
    throw CommandError{ e.what() };
  }
  const std::string deviceName = device ? device->deviceName() : std::string();
  svx::Renderer renderer(volume, std::move(device));
  vtkSmartPointer<vtkCamera> camera = initialCamera(info, width, height, args);
  svx::RenderedImage first;
  int framesUntilComplete = 1;
  double firstFrameMs = 0.0;
  double completeFrameMs = 0.0;
  const auto draw = [&]
  { return renderer.render(vtkSplitVoxelCamera::FromVTK(camera, width, height), transfer->GetTable(), settings); };
  try
  {
    first = draw();
    firstFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - opened).count();
    // A still camera: frames as bricks arrive, until the cut is complete.
    for (; !first.complete && framesUntilComplete < 10000; ++framesUntilComplete)
    {
      renderer.waitForLoading();
      first = draw();
    }
    if (args.progressive || args.frames > 0)
    {
      // The view once more, everything resident: what a complete frame costs.
      const svx::RenderedImage again = draw();
      completeFrameMs = again.cutMilliseconds + again.renderMilliseconds;
    }
  }
  catch (const std::invalid_argument& e)
  {
    throw CommandError{ e.what() };
  }
  catch (const std::runtime_error& e)
  {
    throw CommandError{ e.what() };
  }
  if (first.coarsened)
  {
    std::cerr << "svx render: the cut asked for does not fit the memory budget of " << (first.budgetBytes >> 20)
              << " MiB; drawn coarser (tolerance " << first.pixelTolerance << ", level " << first.forcedLevel << ")\n";
  }
  std::vector<double> frames, cuts, renders, kernels;
  size_t uploaded = first.bytesUploaded;
  std::vector<uint64_t> loadedPerFrame;
  int completeFrames = 0;
  for (int k = 0; k < args.frames; ++k)
  {
    camera->Azimuth(360.0 / args.frames);
    const uint64_t loadedBefore = renderer.bricksLoaded();
    const svx::RenderedImage frame = draw();
    frames.push_back(frame.cutMilliseconds + frame.renderMilliseconds);
    cuts.push_back(frame.cutMilliseconds);
    renders.push_back(frame.renderMilliseconds);
    kernels.push_back(frame.device.kernelMilliseconds);
    uploaded += frame.bytesUploaded;
    loadedPerFrame.push_back(frame.bricksLoaded - loadedBefore);
    completeFrames += frame.complete ? 1 : 0;
  }
  if (frames.empty())
  {
    frames.push_back(first.cutMilliseconds + first.renderMilliseconds);
    cuts.push_back(first.cutMilliseconds);
    renders.push_back(first.renderMilliseconds);
    kernels.push_back(first.device.kernelMilliseconds);
  }
  writeImage(args.output, first);
  if (!args.idMap.empty())
  {
    writeIdMap(args.idMap, first, info.codec);
  }
  const nlohmann::json report = {
    { "image", args.output },
    { "size", { width, height } },
    { "mode", args.mode },
    { "tolerance", args.tolerance },
    { "level", args.level },
    { "threads", args.threads > 0 ? args.threads : tbb::info::default_concurrency() },
    { "render_ms_median", median(renders) },
    { "image_step", first.imageStep },
    { "cut_ms_median", median(cuts) },
    { "frames_ms", frames },
    { "cut_bricks", first.cutBricks },
    { "cut_voxels", first.cutCells },
    { "bricks_touched", first.bricksTouched },
    { "budget_bytes", first.budgetBytes },
    { "resident_bytes_peak", renderer.residentBytesPeak() },
    { "bricks_loaded", renderer.bricksLoaded() },
    { "bricks_evicted", renderer.bricksEvicted() },
    { "frames_until_complete", framesUntilComplete },
    { "complete", first.complete },
    { "first_frame_ms", firstFrameMs },
    { "complete_frame_ms", completeFrameMs },
    { "coarsened", first.coarsened },
    { "tolerance_used", first.pixelTolerance },
    { "level_used", first.forcedLevel },
    { "frames_bricks_loaded", loadedPerFrame },
    { "frames_complete", completeFrames },
    { "backend", first.backend },
    { "device_name", deviceName },
    { "device_budget_bytes", first.deviceBudgetBytes },
    { "bytes_uploaded", uploaded },
    { "kernel_ms_median", median(kernels) },
    { "peak_rss_bytes", peakResidentBytes() },
  };
  return report;
}

nlohmann::json renderDefaultView(const std::string& input, const std::string& image, int threads)
{
  RenderRequest request;
  request.input = input;
  request.output = image;
  request.threads = threads;
  return renderToFiles(request);
}

} // namespace svxtool
