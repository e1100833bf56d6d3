/**
 * @file SplitVoxelVolume.h
 * @brief A converted volume: what the input was, how it was fitted, and its levels of split
 * voxels, finest first.
 */
#pragma once

#include "FitParameters.h"
#include "ScalarType.h"
#include "SplitVoxelLevel.h"
#include "ValueCodec.h"
#include "Volume.h"

#include <glm/glm.hpp>

#include <vector>

namespace svx
{

struct VolumeInfo
{
  Dims dims{ 0 };
  glm::dvec3 spacing{ 1.0 };
  glm::dvec3 origin{ 0.0 };
  ScalarType scalarType = ScalarType::UInt8;
  ValueCodec codec;
  FitParameters fit;

  VolumeKind kind() const { return codec.kind(); }
};

struct SplitVoxelVolume
{
  VolumeInfo info;
  std::vector<SplitVoxelLevel> levels;
};

} // namespace svx
