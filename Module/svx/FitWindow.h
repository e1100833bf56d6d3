/**
 * @file FitWindow.h
 * @brief The (N + 2M)^3 neighbourhood of one block that a split voxel is fitted to.
 *
 * Window voxels outside the volume are left out. Positions are in the block's local frame
 * (the block is [0,1]^3), so fitted planes come out in that frame.
 */
#pragma once

#include "FitParameters.h"
#include "Volume.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace svx
{

struct WindowVoxel
{
  glm::vec3 position; ///< voxel centre in the block's local frame
  uint16_t code;
  bool inBlock; ///< inside the N^3 block rather than the overlap
};

class FitWindow
{
public:
  /// Fills the window of block b (in block units) of a code volume.
  void gather(const VolumeView<uint16_t>& codes, const Dims& block, const FitParameters& params);
  /// Fills the window from explicit voxels (tests and synthetic fits).
  void assign(std::vector<WindowVoxel> voxels, int blockSize);

  const std::vector<WindowVoxel>& voxels() const { return Voxels; }
  int blockSize() const { return BlockSize; }

private:
  std::vector<WindowVoxel> Voxels;
  int BlockSize = 2;
};

} // namespace svx
