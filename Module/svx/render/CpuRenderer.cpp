#include "CpuRenderer.h"

#include "RayCaster.h"

#include <tbb/enumerable_thread_specific.h>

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

/// The leaf's box of visible macro cells, in cells.
void visibleBox(const CellGridView& g, Leaf& leaf)
{
  const Dims macroLo = leaf.lo / MacroCellEdge;
  const Dims macroHi = (leaf.hi + (MacroCellEdge - 1)) / MacroCellEdge;
  Dims lo = macroHi, hi = macroLo;
  for (int z = macroLo.z; z < macroHi.z; ++z)
    for (int y = macroLo.y; y < macroHi.y; ++y)
      for (int x = macroLo.x; x < macroHi.x; ++x)
      {
        if (g.macroCellVisible(Dims(x, y, z)))
        {
          lo = glm::min(lo, Dims(x, y, z));
          hi = glm::max(hi, Dims(x, y, z) + 1);
        }
      }
  if (hi.x <= lo.x)
  {
    leaf.visibleLo = leaf.visibleHi = leaf.lo; // nothing visible: an empty box
    return;
  }
  leaf.visibleLo = glm::clamp(lo * MacroCellEdge, leaf.lo, leaf.hi);
  leaf.visibleHi = glm::clamp(hi * MacroCellEdge, leaf.lo, leaf.hi);
}

BrickKey keyOf(Representation representation, const CutLeaf& leaf)
{
  return { representation, leaf.level, leaf.brick };
}

/// Missing bricks in the order to load them: coarse before fine, then near before far by groups
/// of 4^3 bricks, each group in x-fastest order, so that the neighbours whose faces a brick's
/// apron takes are still decoded when its siblings load.
std::vector<BrickKey> loadingOrder(const std::vector<CutLeaf>& leaves, const std::vector<int>& slots,
  Representation representation, int brickSize, const Camera& camera, const glm::vec3& origin,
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
      order.push_back({ o, keyOf(representation, leaf) });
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

CpuRenderer::CpuRenderer(std::shared_ptr<const VolumeSource> volume)
  : Volume(std::move(volume))
{
}

const OctreeIndex& CpuRenderer::index(Representation representation)
{
  auto& slot = Indexes[representation];
  if (!slot)
  {
    slot = std::make_unique<OctreeIndex>(*Volume, representation);
  }
  return *slot;
}

void CpuRenderer::waitForLoading()
{
  if (Cache)
  {
    Cache->waitForLoaded(FrameInterval);
    Cache->rethrowLoadingError();
  }
}

BrickCache& CpuRenderer::cache(Representation representation, const RenderSettings& settings)
{
  const size_t budget = settings.memoryBudget ? settings.memoryBudget : defaultMemoryBudget();
  if (!Cache || Cache->representation() != representation || Cache->budgetBytes() != budget)
  {
    Cache.reset(); // its memory back before the next takes its own
    Cache = std::make_unique<BrickCache>(Volume, representation, budget, settings.loadingThreads);
  }
  return *Cache;
}

RenderedImage CpuRenderer::render(
  const Camera& camera, const TransferFunctionTable& transfer, const RenderSettings& settings, const float* rayLimits)
{
  RenderedImage image;
  image.width = camera.width;
  image.height = camera.height;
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
  const VisibleCodes visible(transfer);
  const bool labels = info.kind() == VolumeKind::Labels;
  const int brickSize = octree.brickSize();
  // Interpolation blends a cell with its neighbours, so their codes count for its macro cell.
  const bool blends = representation == Representation::Linear ||
    (representation == Representation::Split && settings.reconstruction.split == SplitReconstruction::Smooth &&
      !labels);
  const int apron = blends ? 1 : 0;
  BrickCache& cache = this->cache(representation, settings);

  // The cut, coarsened until it fits the cache, less a slot for the root and one to spare
  // (while bricks load, an ancestor stands for each missing one).
  CutRequest request = settings.cut;
  Cut cut = selectCut(octree, camera, origin, spacing, visible, request);
  const size_t fits = cache.holdsEverything() ? static_cast<size_t>(cache.capacity())
                                              : static_cast<size_t>(std::max(cache.capacity() - 2, 0));
  while (cut.leaves.size() > fits)
  {
    const bool coarsest =
      request.forcedLevel >= 0 ? request.forcedLevel >= octree.coarsestLevel() : request.pixelTolerance > 1e6f;
    if (coarsest)
    {
      throw std::runtime_error("a memory budget of " + std::to_string(cache.budgetBytes() >> 20) +
        " MiB holds no cut of this volume (" + std::to_string(cache.layout().bytes) + " bytes per brick)");
    }
    if (request.forcedLevel >= 0)
    {
      ++request.forcedLevel;
    }
    else
    {
      request.pixelTolerance *= 1.5f;
    }
    cut = selectCut(octree, camera, origin, spacing, visible, request);
    image.coarsened = true;
  }
  image.pixelTolerance = request.pixelTolerance;
  image.forcedLevel = request.forcedLevel;

  // The cut's bricks in the cache: the root always (every missing brick has it for an
  // ancestor), the others as they are resident, loaded or, if asked, waited for.
  cache.beginFrame(visible);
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
        const std::optional<int> slot = cache.use(keyOf(representation, cut.leaves[i]));
        slots[i] = slot ? *slot : -1;
        missing += slot ? 0 : 1;
      }
    }
    return missing;
  };
  size_t missing = resolve();
  while (missing && settings.waitForBricks)
  {
    cache.request(loadingOrder(cut.leaves, slots, representation, brickSize, camera, origin, spacing));
    cache.waitForLoaded(FrameInterval);
    cache.rethrowLoadingError();
    missing = resolve();
  }
  if (missing)
  {
    cache.rethrowLoadingError();
    cache.request(loadingOrder(cut.leaves, slots, representation, brickSize, camera, origin, spacing));
  }

  RenderScene scene;
  scene.pool = cache.layout().view(cache.bytes(), apron);
  scene.mode = settings.mode;
  std::vector<Leaf> leaves;
  for (size_t i = 0; i < cut.leaves.size(); ++i)
  {
    const CutLeaf& leaf = cut.leaves[i];
    const Dims cells = levelDims(info.dims, leaf.level);
    Leaf l;
    l.slot = slots[i];
    l.level = leaf.level;
    l.levelDims = cells;
    l.slotOrigin = slotOrigin(leaf.brick, brickSize);
    l.lo = leaf.brick * brickSize;
    l.hi = glm::min(l.lo + brickSize, cells);
    l.boxLo = l.lo * (1 << leaf.level);
    l.boxHi = l.hi * (1 << leaf.level);
    if (l.slot < 0)
    {
      // The finest resident ancestor, over the leaf's voxels.
      for (int level = leaf.level + 1; level <= root && l.slot < 0; ++level)
      {
        const Dims brick = l.boxLo / (brickSize << level);
        const std::optional<int> slot = octree.hasLevel(level) ? cache.use({ representation, level, brick }) : std::nullopt;
        if (slot)
        {
          const int edge = 1 << level;
          const Dims ancestorCells = levelDims(info.dims, level);
          const Dims lo = brick * brickSize;
          const Dims hi = glm::min(lo + brickSize, ancestorCells);
          l.slot = *slot;
          l.level = level;
          l.levelDims = ancestorCells;
          l.slotOrigin = slotOrigin(brick, brickSize);
          l.lo = glm::clamp(l.boxLo / edge, lo, hi);
          l.hi = glm::clamp((l.boxHi + (edge - 1)) / edge, lo, hi);
        }
      }
      ++image.bricksMissing;
    }
    visibleBox(leafCells(scene, l), l);
    leaves.push_back(l);
  }
  image.complete = image.bricksMissing == 0;

  scene.volumeDims = info.dims;
  scene.origin = origin;
  scene.spacing = spacing;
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
  image.cutBricks = cut.leaves.size();
  image.cutCells = cut.cells;
  image.cutMilliseconds = millisecondsSince(cutStart);

  const auto renderStart = std::chrono::steady_clock::now();
  // Each thread marks the leaves its rays enter; the marks are merged after the frame.
  tbb::enumerable_thread_specific<std::vector<uint8_t>> touched(std::vector<uint8_t>(leaves.size(), 0));
  const PixelRays rays(camera);
  if (!leaves.empty())
  {
    parallelForRows(camera.height, 1, settings.task,
      [&](int y, int)
      {
        uint8_t* marks = touched.local().data();
        for (int x = 0; x < camera.width; ++x)
        {
          const size_t p = static_cast<size_t>(y) * static_cast<size_t>(camera.width) + static_cast<size_t>(x);
          const float limit = rayLimits ? rayLimits[p] : raycast::Infinity;
          const RayResult r = castRay(scene, rays(x, y), limit, marks);
          image.rgba[p] = glm::vec4(r.color, r.alpha);
          image.hitDepth[p] = r.hitT;
          image.hitCode[p] = r.hitCode;
        }
      });
  }
  image.renderMilliseconds = millisecondsSince(renderStart);
  std::vector<uint8_t> any(leaves.size(), 0);
  for (const std::vector<uint8_t>& marks : touched)
  {
    std::transform(marks.begin(), marks.end(), any.begin(), any.begin(), [](uint8_t a, uint8_t b) { return a | b; });
  }
  image.bricksTouched = static_cast<size_t>(std::count(any.begin(), any.end(), 1));
  image.budgetBytes = cache.budgetBytes();
  image.residentBytes = cache.residentBytes();
  image.residentBytesPeak = cache.residentBytesPeak();
  image.bricksLoaded = cache.bricksLoaded();
  image.bricksEvicted = cache.bricksEvicted();
  return image;
}

} // namespace svx
