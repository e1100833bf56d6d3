/**
 * @file Renderer.h
 * @brief The renderer: selects the cut, finds its bricks in the brick cache (BrickCache.h) and
 * casts one ray per pixel (RayCaster.h), on the CPU threads (the reference) or on a device
 * (DeviceBackend.h), whose pool mirrors the bricks the frames use (DevicePool.h). A brick that
 * is not resident yet is asked for and drawn from its finest resident ancestor, unless the
 * frame waits for the whole cut. Where a volume keeps its input level, the CPU draws it beneath
 * the split levels (from a brick cache of its own). The image is the same for any number of
 * threads and, once the cut is complete, for any budget that holds it.
 */
#pragma once

#include "../Parallel.h"
#include "../cache/BrickCache.h"
#include "../octree/VolumeSource.h"
#include "Camera.h"
#include "CutSelection.h"
#include "DeviceBackend.h"
#include "DevicePool.h"
#include "RenderScene.h"
#include "TransferFunctionTable.h"

#include <glm/glm.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace svx
{

struct RenderSettings
{
  RenderMode mode = RenderMode::Split;
  CutRequest cut;
  /// A negative shading.fullShadingGradient becomes 1/16 of the code range per voxel for
  /// intensities (a homogeneous region's noise stays nearly unshaded, a boundary is fully
  /// shaded at every level) and 0 for labels (any change of label is a boundary).
  Shading shading;
  Reconstruction reconstruction;
  float earlyTermination = 0.99f;
  float hitOpacity = 0.5f;
  /// Clipping planes and cropping (RayClip.h), in the coordinates of the volume's origin and
  /// spacing (the data's, before a vtkVolume's matrix).
  RayClip clip;
  BlendMode blend = BlendMode::Composite;
  /// Blends other than composite and the extremes: the codes the average takes, the
  /// isovalues, and the length a sample stands for (0: the input level's sample step, the
  /// smallest spacing over samplesPerCell).
  BlendParameters blending{ 0.0f };
  /// The volume ends at its outermost voxels' centres, as VTK's bounds do (RenderScene.h).
  bool centreBounds = false;
  /// Image-space level of detail (CpuRays.h): pixels between the rays of the first grid, 0 to
  /// choose it from the pixel tolerance (imageStepForTolerance; 1 where a level is forced), and
  /// the colour difference between neighbouring rays above which their block is refined.
  int imageStep = 0;
  float imageThreshold = 0.25f;
  /// What an interactive frame takes for imageThreshold (the mapper's, ParaView's).
  float interactiveImageThreshold = 0.5f;
  TaskOptions task;
  /// Bytes the brick caches may take; 0: defaultMemoryBudget(). Split levels over an input
  /// level give it up to half, as far as its bricks need. A cut that does not fit is coarsened
  /// (a larger pixel tolerance, or a coarser forced level) until it does.
  size_t memoryBudget = 0;
  /// Wait until every brick of the cut is resident (the complete picture); otherwise draw what
  /// is resident, ancestors for the rest, and leave the loading threads at work (idle ones are
  /// given the missing bricks once the frame is drawn, so that they do not slow it).
  bool waitForBricks = true;
  int loadingThreads = 2;
  /// Bytes the device pool may take; 0: half the device's free memory. The cut fits both.
  size_t deviceMemoryBudget = 0;
  /// Bytes of bricks a frame may upload to the device (0: no limit); the rest are drawn from
  /// their finest ancestor on the device and uploaded by the frames after. Frames that wait
  /// for their bricks upload them all.
  size_t deviceUploadLimit = 0;
};

struct RenderedImage
{
  int width = 0;
  int height = 0;
  /// Premultiplied colour and opacity, bottom row first (as VTK images).
  std::vector<glm::vec4> rgba;
  /// World distance along each pixel's ray where opacity reached the hit opacity, or -1.
  std::vector<float> hitDepth;
  /// Value code crossed there (meaningful where hitDepth >= 0).
  std::vector<uint16_t> hitCode;
  // What the frame cost.
  size_t cutBricks = 0;
  size_t cutCells = 0;
  size_t bricksTouched = 0;
  double cutMilliseconds = 0.0;
  double renderMilliseconds = 0.0;
  int imageStep = 1; ///< pixels between the first grid's rays
  // The brick cache.
  /// Every brick of the cut was drawn (none from an ancestor).
  bool complete = true;
  size_t bricksMissing = 0;
  /// The tolerance and forced level the cut was chosen with, and whether the budget made them
  /// coarser than asked.
  float pixelTolerance = 1.0f;
  int forcedLevel = -1;
  bool coarsened = false;
  size_t budgetBytes = 0;
  size_t residentBytes = 0;
  size_t residentBytesPeak = 0;
  uint64_t bricksLoaded = 0; ///< since the cache was made
  uint64_t bricksEvicted = 0;
  // Where the rays were cast: "cpu", or the device backend's name ("cuda", "host").
  std::string backend = "cpu";
  size_t deviceBudgetBytes = 0;
  size_t deviceResidentBytes = 0;
  size_t bytesUploaded = 0;      ///< bricks, and the visibility the transfer function changed
  size_t tableBytesUploaded = 0; ///< cut, index, transfer function, ray limits
  size_t bricksUploaded = 0;
  size_t deviceBricksUsed = 0;   ///< distinct bricks the frame drew
  size_t deviceBricksHit = 0;    ///< of those, on the device already
  DeviceTimings device;
};

class Renderer
{
public:
  /// Rays on the CPU threads, or on `device` when given.
  explicit Renderer(std::shared_ptr<const VolumeSource> volume, std::unique_ptr<DeviceBackend> device = nullptr);
  ~Renderer();

  /// "cpu", or the device backend's name.
  std::string backend() const { return Device ? Device->name() : "cpu"; }

  const VolumeSource& volume() const { return *Volume; }
  /// Bricks are being loaded for the last frame's cut: another frame would show more.
  bool loading() const { return (Cache && !Cache->idle()) || (InputCache && !InputCache->idle()); }
  /// The brick caches' figures so far (of the representation drawn last, and its input level).
  size_t residentBytesPeak() const;
  uint64_t bricksLoaded() const;
  uint64_t bricksEvicted() const;
  /// Waits for the bricks the last frame asked for: a frame interval (30 ms, the mapper's), or
  /// until none is coming.
  void waitForLoading();
  static constexpr std::chrono::milliseconds FrameInterval{ 30 };

  /// One frame. `rayLimits`, when given, holds per pixel the world distance where opaque
  /// geometry stops the ray.
  RenderedImage render(const Camera& camera, const TransferFunctionTable& transfer, const RenderSettings& settings,
    const float* rayLimits = nullptr);

private:
  const OctreeIndex& index(Representation representation);
  /// The first error of either cache's loading threads, rethrown.
  void rethrowLoadingErrors() const;
  BrickCache& cache(Representation representation, const RenderSettings& settings);
  DevicePool& devicePool(const BrickCache& cache, const RenderSettings& settings);
  /// The device pools' budget: the split levels' and what the input level's slots take.
  size_t deviceBudgetBytes() const;

  std::shared_ptr<const VolumeSource> Volume;
  std::map<Representation, std::unique_ptr<OctreeIndex>> Indexes;
  /// Of the representation drawn last (another one replaces it).
  std::unique_ptr<BrickCache> Cache;
  /// Split levels: the input level's bricks beneath them, where the volume keeps it and the
  /// settings take it.
  std::unique_ptr<BrickCache> InputCache;
  size_t CacheBudget = 0; ///< what the two were made for
  std::unique_ptr<DeviceBackend> Device;
  std::unique_ptr<DevicePool> Pool;      ///< for Cache's representation
  std::unique_ptr<DevicePool> InputPool; ///< for InputCache's bricks, in the same device memory
  std::optional<size_t> DefaultDeviceBudget;
};

} // namespace svx
