/**
 * @file SplitVoxelLevel.h
 * @brief One level of split voxels: a regular grid of them over the input volume.
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace svx
{

/// What the per-sample code needs of a level: plain pointer and sizes.
struct LevelView
{
  const SplitVoxel* voxels = nullptr;
  Dims dims{ 0 };
  int blockSize = 1;

  /// The sharp value code at a point given in input-voxel units (voxel i spans [i, i + 1)).
  SVX_HOSTDEV uint16_t sample(const glm::vec3& point) const
  {
    const glm::vec3 blockPoint = point / static_cast<float>(blockSize);
    const Dims cell = glm::clamp(Dims(glm::floor(blockPoint)), Dims(0), dims - 1);
    return sampleSplitVoxel(voxels[linearIndex(dims, cell.x, cell.y, cell.z)], blockPoint - glm::vec3(cell));
  }
};

struct SplitVoxelLevel
{
  /// Input voxels per split-voxel edge (N at the finest level).
  int blockSize = 2;
  /// Split voxels per axis.
  Dims dims{ 0 };
  std::vector<SplitVoxel> voxels;

  size_t splitCount() const;
  /// Fraction of split (non-uniform) voxels, 0 to 1.
  double splitFraction() const;
  /// Encoded size: 4 + 2 * valueBytes bytes per split voxel.
  size_t bytes(int valueBytes) const { return voxels.size() * static_cast<size_t>(4 + 2 * valueBytes); }
  /// The level number: the voxel edge spans 2^level input voxels (-1 when N is no power of 2).
  int levelNumber() const;

  LevelView view() const { return { voxels.data(), dims, blockSize }; }
};

} // namespace svx
