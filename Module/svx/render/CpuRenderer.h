/**
 * @file CpuRenderer.h
 * @brief The reference renderer: selects the cut, gathers the levels it uses, and casts one ray
 * per pixel on the CPU threads (RayCaster.h). The image is the same for any number of threads.
 */
#pragma once

#include "../Parallel.h"
#include "TransferFunctionTable.h"
#include "../octree/VolumeSource.h"
#include "Camera.h"
#include "CutSelection.h"
#include "MacroCells.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <memory>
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
  TaskOptions task;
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
};

class CpuRenderer
{
public:
  explicit CpuRenderer(std::shared_ptr<const VolumeSource> volume);

  const VolumeSource& volume() const { return *Volume; }

  /// One frame. `rayLimits`, when given, holds per pixel the world distance where opaque
  /// geometry stops the ray.
  RenderedImage render(const Camera& camera, const TransferFunctionTable& transfer, const RenderSettings& settings,
    const float* rayLimits = nullptr);

private:
  const OctreeIndex& index(Representation representation);

  std::shared_ptr<const VolumeSource> Volume;
  std::map<Representation, std::unique_ptr<OctreeIndex>> Indexes;
  /// A level in use: its cells, kept loaded between frames, and their macro-cell ranges.
  struct HeldLevel
  {
    std::shared_ptr<const void> cells;
    std::shared_ptr<const MacroRanges> ranges;
    int apron = 0; ///< of the ranges
    /// Split levels of intensities: the cells' mean values, for shading.
    std::shared_ptr<const std::vector<float>> means;
  };
  std::map<std::pair<Representation, int>, HeldLevel> Held;
};

} // namespace svx
