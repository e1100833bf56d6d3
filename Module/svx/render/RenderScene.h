/**
 * @file RenderScene.h
 * @brief Everything a ray needs, as plain views (pointers and sizes, no containers), so that
 * the same per-ray code runs in the CPU loop and, later, in a CUDA kernel.
 *
 * The volume sits in voxel space [0, dims] (voxel i spans [i, i + 1)); its voxel i has its
 * centre at world position origin + i * spacing. The cut is a set of leaves, bricks of cells at
 * various levels that together cover the volume; a coarse index grid tells which leaf holds a
 * point (-1: nothing visible there). Split levels may have the input's own voxels beneath them
 * (the input level, level 0 of the trilinear pyramid): its leaves are read from their own pool
 * and drawn as the trilinear pyramid draws them.
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "RayClip.h"
#include "TransferFunctionTable.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

/// A cell's plane as rays test it (the slots of split levels of intensities keep one per
/// cell, decoded): the unit normal and the offset (PlaneCode.h); a cell without a plane has
/// (0, 0, 0, 1), every point in front.
struct RayPlane
{
  glm::vec3 n;
  float offset;
};

/// The distance of a point of the cell's frame ([0, 1]^3) from the plane.
SVX_HOSTDEV inline float rayPlaneDistance(const RayPlane& p, const glm::vec3& local)
{
  return glm::dot(p.n, local - 0.5f) + p.offset;
}

enum class RenderMode : int
{
  Split = 0,   ///< split voxels: two values and a plane per cell
  Nearest = 1, ///< the nearest pyramid: one value per cell
  Linear = 2   ///< the trilinear pyramid: values interpolated between cell centres
};

/// How a ray's samples make its pixel (vtkVolumeMapper's blend modes).
enum class BlendMode : int
{
  Composite = 0, ///< front to back, each sample's colour over what lies behind it
  Maximum = 1,   ///< the largest value along the ray, through the transfer function
  Minimum = 2,   ///< the smallest
  /// VTK's average intensity: the mean, over the ray's samples whose value lies in the average
  /// range, of opacity times the value (normalised to the code range), as a gray level.
  Average = 3,
  /// VTK's additive: the sum over the ray's samples of opacity times the normalised value.
  Additive = 4,
  /// VTK's isosurface: where the values along the ray cross an isovalue, that value's colour
  /// (lit as the sample there) and its opacity over one unit distance, composited front to back.
  Isosurface = 5
};

/// The most isovalues a frame takes.
constexpr int MaxIsoValues = 8;

/// What the blends other than composite and the extremes take (RenderScene::blending): what a
/// sample of average and additive is, the average's codes, the isovalues.
struct BlendParameters
{
  float step = 1.0f;        ///< the length a sample stands for (VTK's sample distance)
  float perCode = 1.0f;     ///< 1 / (codes - 1): a code's value normalised to [0, 1]
  uint16_t averageLow = 0;  ///< the codes the average takes
  uint16_t averageHigh = 0xFFFF;
  /// Isosurface blending: the isovalues, in (fractional) codes, ascending.
  int isoCount = 0;
  float isoValues[MaxIsoValues] = {};
};

/// A light as samples take it, as VTK's mappers take the renderer's lights: a direction,
/// unit, towards the light and the half vector between it and the eye's direction, in the
/// volume's coordinates, and its intensity.
struct DirectionalLight
{
  glm::vec3 towardsLight{ 0.0f, 0.0f, 1.0f };
  glm::vec3 halfway{ 0.0f, 0.0f, 1.0f };
  float intensity = 1.0f;
  /// A headlight: along each ray (light and eye), as VTK's fixed-point mapper lights it.
  bool alongRay = false;
};

/// The most lights a frame takes (a vtkLightKit has 4 or 5).
constexpr int MaxLights = 8;

/// Blinn-Phong with the volume property's coefficients (Lighting.h), under a headlight along
/// each ray, or under the lights given.
struct Shading
{
  bool enabled = true;
  float ambient = 0.1f;
  float diffuse = 0.7f;
  float specular = 0.2f;
  float specularPower = 10.0f;
  /// Gradient strength, in value codes per input voxel, from which a sample is fully shaded;
  /// weaker gradients blend towards the unshaded colour in proportion. 0: fully shaded
  /// wherever the field has a direction. Negative: chosen for the volume (Renderer.h).
  float fullShadingGradient = -1.0f;
  /// -1: a headlight along each ray (svx render's); otherwise these lights, none lit by none.
  int lightCount = -1;
  DirectionalLight lights[MaxLights];
};

/// How the cells of a split level are reconstructed (SplitCells.h).
enum class SplitReconstruction : int
{
  Constant = 0, ///< the paper's: a uniform cell holds its value, a split cell its two values
  /// Intensities: values blended between neighbouring cells, never across a plane
  /// (SplitField.h). Labels are always constant.
  Smooth = 1
};

/// What the cells of a split level shade with (SplitCells.h).
enum class SplitShading : int
{
  Paper = 0,   ///< split cells their plane, uniform cells unshaded (the paper's)
  Planes = 1,  ///< uniform cells too, with the plane of a boundary next to them that the fit kept
  Gradient = 2 ///< intensities: the gradient of the cells' mean values (labels: Planes)
};

/// How cells are reconstructed between their values: the one place of these defaults, which the
/// renderer's settings, the scene, svx render and the mapper share.
struct Reconstruction
{
  SplitReconstruction split = SplitReconstruction::Smooth;
  SplitShading shading = SplitShading::Gradient;
  /// Intensities: split cells join their two values across the plane by a ramp this many input
  /// voxels wide (the edge a scan of a sharp boundary shows); 0: a sharp step (the paper).
  float edgeWidth = 3.0f;
  /// Samples per cell edge where the field varies inside a cell (trilinear, smooth cells).
  float samplesPerCell = 2.0f;
};

/// Cells per macro cell edge, for empty-space skipping inside bricks. A macro cell's range holds
/// the codes of its cells and, where the reconstruction blends neighbours (the macro apron),
/// of the cells next to it (BrickSlot.h).
constexpr int MacroCellEdge = 4;

/// The cells a ray reads in one leaf of the cut: a slot of the brick pool (BrickSlot.h), which
/// holds the leaf's brick and an apron of SlotApron cells from its neighbours, x fastest.
/// Cells are addressed by their place in the level, as if the level were dense.
struct CellGridView
{
  const SplitVoxel* split = nullptr; ///< RenderMode::Split
  const uint16_t* values = nullptr;  ///< Nearest and Linear
  /// Split levels of intensities: each cell's mean value (cellMean, SplitField.h), its plane as
  /// rays test it, the low and high code its field can take, and the octants whose blend meets no
  /// plane (BrickSlot.h).
  const float* means = nullptr;
  const RayPlane* planes = nullptr;
  const uint16_t* fieldRanges = nullptr;
  const uint8_t* planeFree = nullptr;
  Dims dims{ 0 }; ///< the level's cells per axis
  int level = 0;  ///< cells of 2^level voxels
  Dims origin{ 0 }; ///< the level cell of the slot's first stored cell
  Dims stored{ 0 }; ///< cells per axis the slot stores
  /// Per macro cell of the slot, 1 where the transfer function leaves something visible.
  const uint8_t* macroVisible = nullptr;
  Dims macroOrigin{ 0 }; ///< the level's macro cell of the slot's first
  Dims macroDims{ 0 };

  SVX_HOSTDEV int edge() const { return 1 << level; }
  /// Where a cell of the level (within the slot's cells) is stored.
  SVX_HOSTDEV size_t index(const Dims& c) const
  {
    const Dims s = glm::clamp(c - origin, Dims(0), stored - 1);
    return linearIndex(stored, s.x, s.y, s.z);
  }
  SVX_HOSTDEV bool macroCellVisible(const Dims& m) const
  {
    const Dims s = m - macroOrigin;
    return macroVisible[linearIndex(macroDims, s.x, s.y, s.z)] != 0;
  }
};

/// One leaf of the cut as rays see it: the cells [lo, hi) of a level, from one slot of the brick
/// pool, drawn over the voxels [boxLo, boxHi). Usually the leaf's own brick; while that brick
/// is not resident, its finest resident ancestor over the same voxels.
struct Leaf
{
  int slot = 0;
  int level = 0;
  Dims levelDims{ 0 }; ///< cells of the level per axis
  Dims slotOrigin{ 0 }; ///< the level cell of the slot's first stored cell
  Dims lo{ 0 };
  Dims hi{ 0 };
  Dims boxLo{ 0 }; ///< in input voxels
  Dims boxHi{ 0 };
  /// The cells [visibleLo, visibleHi) hold everything the transfer function shows of the leaf
  /// (its visible macro cells); rays walk only that box. Empty when nothing is visible.
  Dims visibleLo{ 0 };
  Dims visibleHi{ 0 };
  /// 1: a leaf of the input level beneath split levels (RenderScene::inputPool, value codes).
  int input = 0;
};

/// The brick pool's slots as rays read them: one flat array of slots of `slotBytes` each, and
/// where each part lies in a slot (SlotLayout, BrickSlot.h).
struct SlotPoolView
{
  const uint8_t* bytes = nullptr;
  size_t slotBytes = 0;
  size_t meansOffset = 0;   ///< 0: no means, block ranges nor plane-free octants
  size_t planesOffset = 0;
  size_t fieldRangesOffset = 0;
  size_t planeFreeOffset = 0;
  size_t visibleOffset = 0; ///< the macro cells' visibility for the scene's macro apron
  int stored = 0;           ///< cells per axis a slot stores
  int apron = 0;            ///< cells of the apron
  int macroCells = 0;       ///< macro cells per axis a slot covers
};

struct RenderScene
{
  Dims volumeDims{ 0 };
  glm::vec3 origin{ 0.0f };
  glm::vec3 spacing{ 1.0f };
  glm::vec3 inverseSpacing{ 1.0f }; ///< 1 / spacing
  float minSpacing = 1.0f; ///< the smallest of spacing's components
  RenderMode mode = RenderMode::Split;
  SlotPoolView pool;
  /// Split mode: the slots of the input level's bricks (Leaf::input), where it is drawn.
  SlotPoolView inputPool;
  const Leaf* leaves = nullptr;
  int leafCount = 0;
  /// Leaf of each index cell (indexEdge voxels on a side), or -1.
  const int32_t* index = nullptr;
  Dims indexDims{ 0 };
  int indexEdge = 1;
  TransferFunctionView transfer;
  VisibleCodeView visible;
  Shading shading;
  /// Label volumes: values are categories, never interpolated nor differentiated.
  bool labels = false;
  Reconstruction reconstruction;
  /// Rays stop once this much opacity has gathered.
  float earlyTermination = 0.99f;
  /// The opacity at which a ray records its hit (depth and id map).
  float hitOpacity = 0.5f;
  /// Clipping planes and cropping, in the coordinates of origin and spacing.
  RayClip clip;
  /// Other than composite, every value counts (visible: every code); isosurfaces are shaded,
  /// the other blends not.
  BlendMode blend = BlendMode::Composite;
  BlendParameters blending;
  /// The volume ends at its outermost voxels' centres, as VTK's bounds do (the mapper's);
  /// otherwise at their outer faces, every cell whole.
  bool centreBounds = false;
};

/// The cells of a leaf, from its slot.
SVX_HOSTDEV inline CellGridView leafCells(const RenderScene& scene, const Leaf& leaf)
{
  const bool input = leaf.input != 0;
  const SlotPoolView& pool = input ? scene.inputPool : scene.pool;
  const uint8_t* slot = pool.bytes + static_cast<size_t>(leaf.slot) * pool.slotBytes;
  CellGridView g;
  if (scene.mode == RenderMode::Split && !input)
  {
    g.split = reinterpret_cast<const SplitVoxel*>(slot);
    if (pool.meansOffset)
    {
      g.means = reinterpret_cast<const float*>(slot + pool.meansOffset);
      g.planes = reinterpret_cast<const RayPlane*>(slot + pool.planesOffset);
      g.fieldRanges = reinterpret_cast<const uint16_t*>(slot + pool.fieldRangesOffset);
      g.planeFree = slot + pool.planeFreeOffset;
    }
  }
  else
  {
    g.values = reinterpret_cast<const uint16_t*>(slot);
  }
  g.dims = leaf.levelDims;
  g.level = leaf.level;
  g.origin = leaf.slotOrigin;
  g.stored = Dims(pool.stored);
  g.macroVisible = slot + pool.visibleOffset;
  g.macroOrigin = (leaf.slotOrigin + pool.apron) / MacroCellEdge;
  g.macroDims = Dims(pool.macroCells);
  return g;
}

} // namespace svx
