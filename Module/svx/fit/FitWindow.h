/**
 * @file FitWindow.h
 * @brief The (N + 2M)^3 neighbourhood of one block that a split voxel is fitted to.
 *
 * Window voxels outside the volume are left out. Positions are in the block's local frame
 * (the block is [0,1]^3), so fitted planes come out in that frame. Codes and the coordinates
 * of the positions are kept in contiguous columns so that the fitting loops vectorise; the
 * columns of a window that lies wholly inside the volume come from a table made once.
 */
#pragma once

#include "FitParameters.h"
#include "../Volume.h"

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
  /// Voxel positions as integer columns: position = column / (2 N), where the column holds
  /// 2 * offset + 1 (odd), so that sums over the window are exact and vectorise.
  const int16_t* xs() const { return columns().x.data(); }
  const int16_t* ys() const { return columns().y.data(); }
  const int16_t* zs() const { return columns().z.data(); }
  /// Sum of the integer columns over the window.
  const glm::ivec3& columnSum() const { return columns().sum; }
  /// From integer column units to the block's local frame.
  float columnScale() const { return 0.5f / static_cast<float>(BlockSize); }
  glm::vec3 position(size_t i) const
  {
    return glm::vec3(columns().x[i], columns().y[i], columns().z[i]) * columnScale();
  }
  bool inBlock(size_t i) const { return columns().inBlock[i] != 0; }
  /// The indices of the voxels inside the N^3 block.
  const std::vector<uint32_t>& blockIndices() const { return columns().blockIndices; }
  WindowVoxel voxel(size_t i) const { return { position(i), Codes[i], inBlock(i) }; }
  std::vector<WindowVoxel> voxels() const;
  int blockSize() const { return BlockSize; }

private:
  struct PositionColumns
  {
    std::vector<int16_t> x, y, z;
    std::vector<uint8_t> inBlock;
    std::vector<uint32_t> blockIndices;
    glm::ivec3 sum{ 0 };

    void clear();
    void add(const glm::ivec3& column, bool isInBlock);
  };

  void makeLayout(int n, int m);
  const PositionColumns& columns() const { return UsesLayout ? Layout : Own; }

  std::vector<uint16_t> Codes;
  bool UsesLayout = false;
  PositionColumns Own;    ///< a window clipped by the volume's border, or assigned
  PositionColumns Layout; ///< a whole window, for the current N and M
  int LayoutBlock = -1;
  int LayoutOverlap = -1;
  int BlockSize = 2;
};

} // namespace svx
