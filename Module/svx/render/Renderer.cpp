#include "Renderer.h"

#include "LeafPlacement.h"

#include <algorithm>
#include <chrono>
#include <tuple>

namespace svx
{

namespace
{
Representation representationOf(RenderMode mode)
{
  switch (mode)
  {
    case RenderMode::Nearest:
      return Representation::Nearest;
    case RenderMode::Linear:
      return Representation::Linear;
    default:
      return Representation::Split;
  }
}

BrickKey keyOf(const OctreeIndex& octree, const CutLeaf& leaf)
{
  return { octree.levelRepresentation(leaf.level), leaf.level, leaf.brick };
}

/// Missing bricks in the order to load them: coarse before fine, then near before far by groups
/// of 4^3 bricks, each group in x-fastest order, so that the neighbours whose faces a brick's
/// apron takes are still decoded when its siblings load.
std::vector<BrickKey> loadingOrder(const std::vector<CutLeaf>& leaves, const std::vector<int>& slots,
  const OctreeIndex& octree, int brickSize, const Camera& camera, const glm::vec3& origin,
  const glm::vec3& spacing)
{
  constexpr int Group = 4;
  struct Order
  {
    int coarse;
    float distance;
    int z, y, x;
    bool operator<(const Order& o) const
    {
      return std::tie(coarse, distance, z, y, x) < std::tie(o.coarse, o.distance, o.z, o.y, o.x);
    }
  };
  std::vector<std::pair<Order, BrickKey>> order;
  for (size_t i = 0; i < leaves.size(); ++i)
  {
    if (slots[i] < 0)
    {
      const CutLeaf& leaf = leaves[i];
      const glm::vec3 group = glm::vec3(leaf.brick / Group) + 0.5f;
      const glm::vec3 centre = origin + group * static_cast<float>((brickSize * Group) << leaf.level) * spacing;
      const Order o{ -leaf.level, glm::length(centre - camera.position), leaf.brick.z, leaf.brick.y, leaf.brick.x };
      order.push_back({ o, keyOf(octree, leaf) });
    }
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<BrickKey> keys;
  for (const auto& o : order)
  {
    keys.push_back(o.second);
  }
  return keys;
}

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

Renderer::Renderer(std::shared_ptr<const VolumeSource> volume, std::unique_ptr<DeviceBackend> device)
  : Volume(std::move(volume))
  , Device(std::move(device))
{
}

Renderer::~Renderer()
{
  Pool.reset(); // before their device
  InputPool.reset();
}

const OctreeIndex& Renderer::index(Representation representation)
{
  auto& slot = Indexes[representation];
  if (!slot)
  {
    slot = std::make_unique<OctreeIndex>(*Volume, representation);
  }
  return *slot;
}

void Renderer::waitForLoading()
{
  for (BrickCache* c : { Cache.get(), InputCache.get() })
  {
    if (c && !c->idle())
    {
      c->waitForLoaded(FrameInterval);
    }
  }
  rethrowLoadingErrors();
}

void Renderer::rethrowLoadingErrors() const
{
  for (const BrickCache* c : { Cache.get(), InputCache.get() })
  {
    if (c)
    {
      c->rethrowLoadingError();
    }
  }
}

size_t Renderer::residentBytesPeak() const
{
  return (Cache ? Cache->residentBytesPeak() : 0) + (InputCache ? InputCache->residentBytesPeak() : 0);
}

uint64_t Renderer::bricksLoaded() const
{
  return (Cache ? Cache->bricksLoaded() : 0) + (InputCache ? InputCache->bricksLoaded() : 0);
}

uint64_t Renderer::bricksEvicted() const
{
  return (Cache ? Cache->bricksEvicted() : 0) + (InputCache ? InputCache->bricksEvicted() : 0);
}

BrickCache& Renderer::cache(Representation representation, const RenderSettings& settings)
{
  const size_t budget = settings.memoryBudget ? settings.memoryBudget : defaultMemoryBudget();
  // The input level beneath split levels.
  const bool input = settings.cut.inputLevel && index(representation).hasInputLevel();
  if (!Cache || Cache->representation() != representation || CacheBudget != budget || (InputCache != nullptr) != input)
  {
    CacheBudget = budget;
    Pool.reset();
    InputPool.reset();
    Cache.reset(); // their memory back before the next take their own
    InputCache.reset();
    size_t splitBudget = budget;
    if (input)
    {
      // Up to half the budget, as far as the input level's bricks need.
      InputCache = std::make_unique<BrickCache>(Volume, Representation::Linear, budget / 2, settings.loadingThreads);
      splitBudget = budget - static_cast<size_t>(InputCache->capacity()) * InputCache->layout().bytes;
    }
    Cache = std::make_unique<BrickCache>(Volume, representation, splitBudget, settings.loadingThreads);
  }
  return *Cache;
}

DevicePool& Renderer::devicePool(const BrickCache& cache, const RenderSettings& settings)
{
  if (!DefaultDeviceBudget)
  {
    DefaultDeviceBudget = Device->freeBytes() / 2; // once: the pool itself takes from what is free
  }
  const size_t budget = settings.deviceMemoryBudget ? settings.deviceMemoryBudget : *DefaultDeviceBudget;
  if (!Pool || Pool->budgetBytes() + (InputPool ? InputPool->bytes() : 0) != budget ||
    (InputPool != nullptr) != (InputCache != nullptr))
  {
    Pool.reset();
    InputPool.reset();
    // As the brick caches share theirs: the input level's slots up to half the budget, as far as
    // its bricks need, first in the device's memory; the split levels' after them.
    size_t splitBudget = budget;
    if (InputCache)
    {
      InputPool = std::make_unique<DevicePool>(*Device, InputCache->layout(), budget / 2, InputCache->brickCount());
      splitBudget = budget - InputPool->bytes();
    }
    Pool = std::make_unique<DevicePool>(
      *Device, cache.layout(), splitBudget, cache.brickCount(), InputPool ? InputPool->bytes() : 0);
    Device->allocatePool(Pool->poolOffset() + Pool->bytes());
  }
  return *Pool;
}

size_t Renderer::deviceBudgetBytes() const
{
  return (Pool ? Pool->budgetBytes() : 0) + (InputPool ? InputPool->bytes() : 0);
}

RenderedImage Renderer::render(
  const Camera& camera, const TransferFunctionTable& transfer, const RenderSettings& settings, const float* rayLimits)
{
  RenderedImage image;
  image.width = camera.width;
  image.height = camera.height;
  image.backend = backend();
  const size_t pixels = static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height);
  image.rgba.assign(pixels, glm::vec4(0.0f));
  image.hitDepth.assign(pixels, -1.0f);
  image.hitCode.assign(pixels, 0);

  const auto cutStart = std::chrono::steady_clock::now();
  const Representation representation = representationOf(settings.mode);
  const OctreeIndex& octree = index(representation);
  const VolumeInfo& info = Volume->info();
  const glm::vec3 origin(info.origin);
  const glm::vec3 spacing(info.spacing);
  // Blends other than composite take every value, whatever the transfer function shows.
  const VisibleCodes visible(transfer, settings.blend != BlendMode::Composite);
  const bool labels = info.kind() == VolumeKind::Labels;
  const int brickSize = octree.brickSize();
  // Interpolation blends a cell with its neighbours, so their codes count for its macro cell.
  const bool blends = representation == Representation::Linear ||
    (representation == Representation::Split && settings.reconstruction.split == SplitReconstruction::Smooth &&
      !labels);
  const int apron = blends ? 1 : 0;
  BrickCache& cache = this->cache(representation, settings);
  DevicePool* pool = Device ? &devicePool(cache, settings) : nullptr;

  // The cut, coarsened until it fits the cache (and the device pool), less a slot for the root
  // and one to spare (while bricks load, an ancestor stands for each missing one).
  const auto fitting = [](int capacity, bool everything)
  { return everything ? static_cast<size_t>(capacity) : static_cast<size_t>(std::max(capacity - 2, 0)); };
  size_t fits = fitting(cache.capacity(), cache.holdsEverything());
  if (pool)
  {
    fits = std::min(fits, fitting(pool->capacity(), static_cast<size_t>(pool->capacity()) >= cache.brickCount()));
  }
  // Leaves of the input level have their own cache and device pool (no ancestor there: the
  // split levels').
  const size_t inputFits = !InputCache ? 0
    : InputPool ? static_cast<size_t>(std::min(InputCache->capacity(), InputPool->capacity()))
                : static_cast<size_t>(InputCache->capacity());
  const auto fitsCaches = [&](const Cut& c)
  {
    const size_t input = InputCache
      ? static_cast<size_t>(std::count_if(c.leaves.begin(), c.leaves.end(),
          [&](const CutLeaf& l) { return octree.levelRepresentation(l.level) != representation; }))
      : 0;
    return c.leaves.size() - input <= fits && input <= inputFits;
  };
  const auto cacheOf = [&](const BrickKey& key) -> BrickCache&
  { return key.representation == representation ? cache : *InputCache; };
  CutRequest request = settings.cut;
  request.inputLevel = request.inputLevel && InputCache;
  const Camera inData = cameraInData(camera); // for the cut's cell sizes
  Cut cut = selectCut(octree, inData, origin, spacing, visible, request, settings.clip);
  while (!fitsCaches(cut))
  {
    const bool coarsest =
      request.forcedLevel >= 0 ? request.forcedLevel >= octree.coarsestLevel() : request.pixelTolerance > 1e6f;
    if (coarsest)
    {
      throw std::runtime_error("a memory budget of " + std::to_string(CacheBudget >> 20) +
        " MiB" + (pool ? " (device: " + std::to_string(deviceBudgetBytes() >> 20) + " MiB)" : std::string()) +
        " holds no cut of this volume (" + std::to_string(cache.layout().bytes) + " bytes per brick)");
    }
    if (request.forcedLevel >= 0)
    {
      ++request.forcedLevel;
    }
    else
    {
      request.pixelTolerance *= 1.5f;
    }
    cut = selectCut(octree, inData, origin, spacing, visible, request, settings.clip);
    image.coarsened = true;
  }
  image.pixelTolerance = request.pixelTolerance;
  image.forcedLevel = request.forcedLevel;

  // The cut's bricks in the cache: the root always (every missing brick has it for an
  // ancestor), the others as they are resident, loaded or, if asked, waited for.
  cache.beginFrame(visible);
  if (InputCache)
  {
    InputCache->beginFrame(visible);
  }
  const int root = octree.coarsestLevel();
  const Dims rootGrid = octree.brickGrid(root);
  for (int z = 0; z < rootGrid.z; ++z)
    for (int y = 0; y < rootGrid.y; ++y)
      for (int x = 0; x < rootGrid.x; ++x)
        cache.loadNow({ representation, root, Dims(x, y, z) });
  std::vector<int> slots(cut.leaves.size(), -1);
  const auto resolve = [&]
  {
    size_t missing = 0;
    for (size_t i = 0; i < cut.leaves.size(); ++i)
    {
      if (slots[i] < 0)
      {
        const BrickKey key = keyOf(octree, cut.leaves[i]);
        const std::optional<int> slot = cacheOf(key).use(key);
        slots[i] = slot ? *slot : -1;
        missing += slot ? 0 : 1;
      }
    }
    return missing;
  };
  const auto requestMissing = [&]
  {
    std::vector<BrickKey> split, input;
    for (const BrickKey& key : loadingOrder(cut.leaves, slots, octree, brickSize, inData, origin, spacing))
    {
      (key.representation == representation ? split : input).push_back(key);
    }
    cache.request(std::move(split));
    if (InputCache)
    {
      InputCache->request(std::move(input));
    }
  };
  size_t missing = resolve();
  while (missing && settings.waitForBricks)
  {
    requestMissing();
    waitForLoading();
    missing = resolve();
  }
  // The missing bricks, best first. Loading threads at work get the new order now; idle ones
  // start once the frame is drawn, so as not to slow the frame that stands in for the bricks
  // (the first after opening, or after a jump).
  const bool requestAfterDrawing = missing && !loading();
  if (missing)
  {
    rethrowLoadingErrors();
    if (!requestAfterDrawing)
    {
      requestMissing();
    }
  }

  RenderScene scene;
  scene.pool = cache.layout().view(cache.bytes(), apron);
  if (InputCache)
  {
    scene.inputPool = InputCache->layout().view(InputCache->bytes(), 1); // trilinear: blends
  }
  scene.mode = settings.mode;
  const LeafPlacer place(info, octree, representation, scene);
  std::vector<Leaf> leaves;
  for (size_t i = 0; i < cut.leaves.size(); ++i)
  {
    if (slots[i] >= 0)
    {
      leaves.push_back(place.own(cut.leaves[i], slots[i]));
      continue;
    }
    Leaf l = place.own(cut.leaves[i], -1);
    place.fromAncestor(l, [&](const BrickKey& key) { return cache.use(key); });
    leaves.push_back(l);
    ++image.bricksMissing;
  }
  if (pool)
  {
    image.bricksMissing += placeOnDevice(leaves, place, { &cache, pool }, { InputCache.get(), InputPool.get() },
      visible, settings.waitForBricks ? 0 : settings.deviceUploadLimit);
  }
  image.complete = image.bricksMissing == 0;

  scene.volumeDims = info.dims;
  scene.origin = origin;
  scene.spacing = spacing;
  scene.inverseSpacing = 1.0f / spacing;
  scene.minSpacing = glm::min(spacing.x, glm::min(spacing.y, spacing.z));
  scene.mode = settings.mode;
  scene.leaves = leaves.data();
  scene.leafCount = static_cast<int>(leaves.size());
  scene.index = cut.index.data();
  scene.indexDims = cut.indexDims;
  scene.indexEdge = cut.indexEdge;
  scene.transfer = transfer.view();
  scene.visible = visible.view();
  scene.shading = settings.shading;
  if (scene.shading.fullShadingGradient < 0.0f)
  {
    scene.shading.fullShadingGradient = labels ? 0.0f : static_cast<float>(info.codec.codeCount()) / 16.0f;
  }
  scene.labels = labels;
  scene.reconstruction = settings.reconstruction;
  scene.reconstruction.samplesPerCell = std::max(settings.reconstruction.samplesPerCell, 0.25f);
  scene.reconstruction.edgeWidth = std::max(settings.reconstruction.edgeWidth, 0.0f);
  scene.earlyTermination = settings.earlyTermination;
  scene.hitOpacity = settings.hitOpacity;
  scene.clip = settings.clip;
  scene.blend = settings.blend;
  scene.blending = settings.blending;
  if (!(scene.blending.step > 0.0f))
  {
    scene.blending.step = scene.minSpacing / scene.reconstruction.samplesPerCell;
  }
  scene.transfer.gradientStep = scene.blending.step;
  scene.blending.perCode = 1.0f / static_cast<float>(std::max(static_cast<int>(info.codec.codeCount()) - 1, 1));
  scene.centreBounds = settings.centreBounds;
  image.cutBricks = cut.leaves.size();
  image.cutCells = cut.cells;
  image.cutMilliseconds = millisecondsSince(cutStart);

  ImageSampling sampling;
  sampling.step = settings.imageStep > 0 ? settings.imageStep
    : settings.cut.forcedLevel >= 0      ? 1
                                         : imageStepForTolerance(settings.cut.pixelTolerance);
  sampling.threshold = settings.imageThreshold;
  image.imageStep = sampling.step;
  const auto renderStart = std::chrono::steady_clock::now();
  std::vector<uint8_t> touched(leaves.size(), 0);
  const RayOutputs out{ image.rgba.data(), image.hitDepth.data(), image.hitCode.data(), touched.data() };
  if (pool)
  {
    // The same scene with the device's pointers; tables sent only when they changed.
    using Table = DeviceBackend::Table;
    RenderScene onDevice = scene;
    onDevice.pool.bytes = Device->pool() + pool->poolOffset();
    if (InputPool)
    {
      onDevice.inputPool.bytes = Device->pool() + InputPool->poolOffset();
    }
    onDevice.leaves = static_cast<const Leaf*>(pool->table(Table::Leaves, leaves.data(), leaves.size() * sizeof(Leaf)));
    onDevice.index = static_cast<const int32_t*>(pool->table(Table::Index, cut.index.data(), cut.index.size() * sizeof(int32_t)));
    onDevice.transfer.entries = static_cast<const glm::vec4*>(
      pool->table(Table::Transfer, scene.transfer.entries, static_cast<size_t>(scene.transfer.count) * sizeof(glm::vec4)));
    if (scene.transfer.gradientFactors)
    {
      onDevice.transfer.gradientFactors = static_cast<const float*>(pool->table(Table::GradientOpacity,
        scene.transfer.gradientFactors, static_cast<size_t>(scene.transfer.gradientBins) * sizeof(float)));
    }
    onDevice.visible.below = static_cast<const uint32_t*>(
      pool->table(Table::Visible, scene.visible.below, static_cast<size_t>(scene.visible.count + 1) * sizeof(uint32_t)));
    pool->table(Table::RayLimits, rayLimits, rayLimits ? pixels * sizeof(float) : 0);
    image.device = Device->castRays(onDevice, camera, sampling, out);
    image.deviceBudgetBytes = deviceBudgetBytes();
    image.tableBytesUploaded = pool->tableBytesUploaded();
    for (const DevicePool* p : { pool, InputPool.get() })
    {
      if (p)
      {
        image.deviceResidentBytes += p->residentBytes();
        image.bytesUploaded += p->bytesUploaded();
        image.bricksUploaded += p->bricksUploaded();
        image.deviceBricksUsed += p->bricksUsed();
        image.deviceBricksHit += p->bricksHit();
      }
    }
  }
  else
  {
    castImageOnCpu(scene, camera, rayLimits, settings.task, sampling, out);
  }
  image.renderMilliseconds = millisecondsSince(renderStart);
  image.bricksTouched = static_cast<size_t>(std::count(touched.begin(), touched.end(), 1));
  image.budgetBytes = CacheBudget;
  image.residentBytes = cache.residentBytes() + (InputCache ? InputCache->residentBytes() : 0);
  image.residentBytesPeak = residentBytesPeak();
  image.bricksLoaded = bricksLoaded();
  image.bricksEvicted = bricksEvicted();
  if (requestAfterDrawing)
  {
    requestMissing();
  }
  return image;
}

} // namespace svx
