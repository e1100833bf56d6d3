/**
 * @file RenderScene.h
 * @brief Everything a ray needs, as plain views (pointers and sizes, no containers), so that
 * the same per-ray code runs in the CPU loop and, later, in a CUDA kernel.
 *
 * The volume sits in voxel space [0, dims] (voxel i spans [i, i + 1)); its voxel i has its
 * centre at world position origin + i * spacing. The cut is a set of leaves, bricks of cells at
 * various levels that together cover the volume; a coarse index grid tells which leaf holds a
 * point (-1: nothing visible there).
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "TransferFunctionTable.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

enum class RenderMode : int
{
  Split = 0,   ///< split voxels: two values and a plane per cell
  Nearest = 1, ///< the nearest pyramid: one value per cell
  Linear = 2   ///< the trilinear pyramid: values interpolated between cell centres
};

/// Blinn-Phong with a headlight, the volume property's coefficients (Lighting.h).
struct Shading
{
  bool enabled = true;
  float ambient = 0.1f;
  float diffuse = 0.7f;
  float specular = 0.2f;
  float specularPower = 10.0f;
  /// Gradient strength, in value codes per input voxel, from which a sample is fully shaded;
  /// weaker gradients blend towards the unshaded colour in proportion. 0: fully shaded
  /// wherever the field has a direction. Negative: chosen for the volume (CpuRenderer.h).
  float fullShadingGradient = -1.0f;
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

/// Cells per macro cell edge, for empty-space skipping inside bricks (MacroCells.h).
constexpr int MacroCellEdge = 4;

/// The cells of one level, dense, x fastest.
struct CellGridView
{
  const SplitVoxel* split = nullptr; ///< RenderMode::Split
  const uint16_t* values = nullptr;  ///< Nearest and Linear
  /// Split levels of intensities: each cell's mean value (cellMean, SplitField.h).
  const float* means = nullptr;
  Dims dims{ 0 };
  int level = 0; ///< cells of 2^level voxels
  /// Per macro cell (MacroCells.h), 1 where the transfer function leaves something visible;
  /// null: no skipping.
  const uint8_t* macroVisible = nullptr;
  Dims macroDims{ 0 };

  SVX_HOSTDEV int edge() const { return 1 << level; }
  SVX_HOSTDEV size_t index(const Dims& c) const { return linearIndex(dims, c.x, c.y, c.z); }
};

/// One brick of the cut: cells [lo, hi) of a level.
struct Leaf
{
  int grid = 0; ///< index into RenderScene::grids
  Dims lo{ 0 };
  Dims hi{ 0 };
  /// The cells [visibleLo, visibleHi) hold everything the transfer function shows of the leaf
  /// (its visible macro cells); rays walk only that box. Empty when nothing is visible.
  Dims visibleLo{ 0 };
  Dims visibleHi{ 0 };
};

struct RenderScene
{
  Dims volumeDims{ 0 };
  glm::vec3 origin{ 0.0f };
  glm::vec3 spacing{ 1.0f };
  float minSpacing = 1.0f; ///< the smallest of spacing's components
  RenderMode mode = RenderMode::Split;
  const CellGridView* grids = nullptr;
  int gridCount = 0;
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
};

} // namespace svx
