#include "MemoryLevels.h"

#include <algorithm>
#include <stdexcept>

namespace svx
{

namespace
{
template<class T>
void copyCells(const std::vector<T>& rows, const Dims& dims, int zBegin, std::vector<T>& level)
{
  const size_t slice = static_cast<size_t>(dims.x) * static_cast<size_t>(dims.y);
  std::copy(rows.begin(), rows.end(), level.begin() + static_cast<std::ptrdiff_t>(slice * zBegin));
}

template<class T>
std::vector<T> sliceCells(const std::vector<T>& level, const Dims& dims, int zBegin, int zEnd)
{
  const size_t slice = static_cast<size_t>(dims.x) * static_cast<size_t>(dims.y);
  return std::vector<T>(level.begin() + static_cast<std::ptrdiff_t>(slice * zBegin),
    level.begin() + static_cast<std::ptrdiff_t>(slice * zEnd));
}
} // namespace

MemoryLevels::MemoryLevels(const VolumeInfo& info, int brickSize, const std::vector<LevelShape>& shapes)
{
  Volume.info = info;
  Volume.brickSize = brickSize;
  for (const LevelShape& shape : shapes)
  {
    if (shape.representation == Representation::Split)
    {
      SplitVoxelLevel level;
      level.blockSize = shape.edge();
      level.dims = shape.dims;
      level.voxels.resize(voxelCount(shape.dims));
      Volume.levels.push_back(std::move(level));
    }
    else
    {
      ValueLevel level;
      level.level = shape.level;
      level.dims = shape.dims;
      level.codes.resize(voxelCount(shape.dims));
      (shape.representation == Representation::Nearest ? Volume.nearest : Volume.linear).push_back(std::move(level));
    }
  }
}

void MemoryLevels::commit(
  const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics, const BuildProgress& progress)
{
  for (const PackedLabelRow& s : statistics)
  {
    Statistics[{ s.level, s.z }] = s;
  }
  for (const LevelRows& r : rows)
  {
    if (r.representation == Representation::Split)
    {
      copyCells(r.split, r.dims, r.zBegin, split(r.level).voxels);
    }
    else
    {
      copyCells(r.values, r.dims, r.zBegin, values(r.representation, r.level).codes);
    }
  }
  Progress = progress;
}

SplitVoxelLevel& MemoryLevels::split(int level)
{
  for (SplitVoxelLevel& l : Volume.levels)
  {
    if (l.levelNumber() == level)
    {
      return l;
    }
  }
  throw std::logic_error("no split level " + std::to_string(level));
}

ValueLevel& MemoryLevels::values(Representation representation, int level)
{
  for (ValueLevel& l : representation == Representation::Linear ? Volume.linear : Volume.nearest)
  {
    if (l.level == level)
    {
      return l;
    }
  }
  throw std::logic_error("no pyramid level " + std::to_string(level));
}

std::vector<SplitVoxel> MemoryLevels::readSplit(int level, int zBegin, int zEnd)
{
  const SplitVoxelLevel& l = split(level);
  return sliceCells(l.voxels, l.dims, zBegin, zEnd);
}

std::vector<uint16_t> MemoryLevels::readValues(Representation representation, int level, int zBegin, int zEnd)
{
  const ValueLevel& l = values(representation, level);
  return sliceCells(l.codes, l.dims, zBegin, zEnd);
}

std::vector<PackedLabelRow> MemoryLevels::readStatistics(int level, int zBegin, int zEnd)
{
  std::vector<PackedLabelRow> rows;
  for (int z = zBegin; z < zEnd; ++z)
  {
    const auto it = Statistics.find({ level, z });
    if (it == Statistics.end())
    {
      throw std::logic_error("no label statistics of level " + std::to_string(level) + " row " + std::to_string(z));
    }
    rows.push_back(it->second);
  }
  return rows;
}

void MemoryLevels::dropStatistics(int level)
{
  Statistics.erase(Statistics.lower_bound({ level, 0 }), Statistics.lower_bound({ level + 1, 0 }));
}

void MemoryLevels::finish()
{
  Statistics.clear();
  Progress.complete = true;
}

SplitVoxelVolume MemoryLevels::release()
{
  if (!Progress.complete)
  {
    throw std::logic_error("the build has not finished");
  }
  return std::move(Volume);
}

} // namespace svx
