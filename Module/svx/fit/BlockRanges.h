/**
 * @file BlockRanges.h
 * @brief The smallest and largest code of every block of a slab, so that a block whose whole
 * neighbourhood holds one value (labels) or a narrow range (intensities) is known to be
 * uniform without gathering its window: most blocks of a real volume are.
 */
#pragma once

#include "../Parallel.h"
#include "../Volume.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace svx
{

class BlockRanges
{
public:
  /// Ranges of the N^3 blocks of block rows [rowBegin, rowEnd) (clipped to the grid), over the
  /// voxels of each block that the slab holds.
  BlockRanges(const SlabView<uint16_t>& codes, int blockSize, int rowBegin, int rowEnd, const TaskOptions& options);

  /// Min and max over the blocks within `reach` blocks of b along each axis.
  std::pair<uint16_t, uint16_t> around(const Dims& block, int reach) const;

private:
  Dims Grid;
  int RowBegin;
  int RowEnd;
  std::vector<uint16_t> Low;
  std::vector<uint16_t> High;
};

} // namespace svx
