#include "CpuRenderer.h"

#include "RayCaster.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <chrono>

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
  if (!g.macroVisible)
  {
    leaf.visibleLo = leaf.lo;
    leaf.visibleHi = leaf.hi;
    return;
  }
  const Dims macroLo = leaf.lo / MacroCellEdge;
  const Dims macroHi = (leaf.hi + (MacroCellEdge - 1)) / MacroCellEdge;
  Dims lo = macroHi, hi = macroLo;
  for (int z = macroLo.z; z < macroHi.z; ++z)
    for (int y = macroLo.y; y < macroHi.y; ++y)
      for (int x = macroLo.x; x < macroHi.x; ++x)
      {
        if (g.macroVisible[linearIndex(g.macroDims, x, y, z)])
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
  // Interpolation blends a cell with its neighbours, so their codes count for its macro cell.
  const bool blends = representation == Representation::Linear ||
    (representation == Representation::Split && settings.reconstruction.split == SplitReconstruction::Smooth &&
      !labels);
  const int apron = blends ? 1 : 0;
  const Cut cut = selectCut(octree, camera, origin, spacing, visible, settings.cut);

  // The levels the cut uses, loaded (or kept) whole; leaves point into them.
  std::vector<CellGridView> grids;
  std::vector<std::vector<uint8_t>> macroVisible;
  std::map<int, int> gridOfLevel;
  std::map<std::pair<Representation, int>, HeldLevel> held;
  for (const CutLeaf& leaf : cut.leaves)
  {
    if (gridOfLevel.count(leaf.level))
    {
      continue;
    }
    const std::pair<Representation, int> key{ representation, leaf.level };
    const auto kept = Held.find(key);
    HeldLevel level = kept != Held.end() ? kept->second : HeldLevel{};
    CellGridView g;
    g.level = leaf.level;
    if (representation == Representation::Split)
    {
      auto cells =
        level.cells ? std::static_pointer_cast<const SplitVoxelLevel>(level.cells) : Volume->splitLevel(leaf.level);
      g.split = cells->voxels.data();
      g.dims = cells->dims;
      if (!level.ranges || level.apron != apron)
      {
        level.ranges = std::make_shared<const MacroRanges>(macroRanges(g.split, g.dims, apron));
      }
      if (!labels && !level.means)
      {
        level.means = std::make_shared<const std::vector<float>>(cellMeans(g.split, g.dims));
      }
      g.means = labels ? nullptr : level.means->data();
      level.cells = cells;
    }
    else
    {
      auto cells = level.cells ? std::static_pointer_cast<const ValueLevel>(level.cells)
                               : Volume->valueLevel(representation, leaf.level);
      g.values = cells->codes.data();
      g.dims = cells->dims;
      if (!level.ranges || level.apron != apron)
      {
        level.ranges = std::make_shared<const MacroRanges>(macroRanges(g.values, g.dims, apron));
      }
      level.cells = cells;
    }
    level.apron = apron;
    macroVisible.push_back(visibleMacroCells(*level.ranges, visible));
    g.macroVisible = macroVisible.back().data();
    g.macroDims = level.ranges->dims;
    held[key] = level;
    gridOfLevel[leaf.level] = static_cast<int>(grids.size());
    grids.push_back(g);
  }
  Held = std::move(held);
  std::vector<Leaf> leaves;
  for (const CutLeaf& leaf : cut.leaves)
  {
    Leaf l;
    l.grid = gridOfLevel[leaf.level];
    l.lo = leaf.brick * octree.brickSize();
    l.hi = glm::min(l.lo + octree.brickSize(), grids[static_cast<size_t>(l.grid)].dims);
    visibleBox(grids[static_cast<size_t>(l.grid)], l);
    leaves.push_back(l);
  }

  RenderScene scene;
  scene.volumeDims = info.dims;
  scene.origin = origin;
  scene.spacing = spacing;
  scene.minSpacing = glm::min(spacing.x, glm::min(spacing.y, spacing.z));
  scene.mode = settings.mode;
  scene.grids = grids.data();
  scene.gridCount = static_cast<int>(grids.size());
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
  return image;
}

} // namespace svx
