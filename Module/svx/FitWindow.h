/**
 * @file FitWindow.h
 * @brief The (N + 2M)^3 neighbourhood of one block that a split voxel is fitted to.
 *
 * Window voxels outside the volume are left out. Positions are in the block's local frame
 * (the block is [0,1]^3), so fitted planes come out in that frame. The codes are kept in one
 * contiguous array so that the fitting loops over them vectorise; positions and the in-block
 * flags of a window that lies wholly inside the volume come from a table made once.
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
  /// Fills the window of block b (in block units) of a code volume; the slab must hold every
  /// window voxel inside the volume.
  void gather(const SlabView<uint16_t>& codes, const Dims& block, const FitParameters& params);
  /// Fills the window from explicit voxels (tests and synthetic fits).
  void assign(const std::vector<WindowVoxel>& voxels, int blockSize);

  size_t size() const { return Codes.size(); }
  const std::vector<uint16_t>& codes() const { return Codes; }
  const glm::vec3& position(size_t i) const { return PositionData[i]; }
  bool inBlock(size_t i) const { return InBlockData[i] != 0; }
  WindowVoxel voxel(size_t i) const { return { PositionData[i], Codes[i], inBlock(i) }; }
  std::vector<WindowVoxel> voxels() const;
  int blockSize() const { return BlockSize; }

private:
  void makeLayout(int n, int m);

  std::vector<uint16_t> Codes;
  const glm::vec3* PositionData = nullptr;
  const uint8_t* InBlockData = nullptr;
  // A window clipped by the volume's border lists its own positions.
  std::vector<glm::vec3> Positions;
  std::vector<uint8_t> InBlock;
  // The layout of a whole window, for the current N and M.
  std::vector<glm::vec3> LayoutPositions;
  std::vector<uint8_t> LayoutInBlock;
  int LayoutBlock = -1;
  int LayoutOverlap = -1;
  int BlockSize = 2;
};

} // namespace svx
