/**
 * @file SplitVoxelVolume.h
 * @brief A converted volume in memory: what the input was, how it was fitted, its levels of
 * split voxels (finest first) and, when built, the nearest and linear pyramids (level 0 first).
 */
#pragma once

#include "../fit/FitParameters.h"
#include "LevelLayout.h"
#include "../ScalarType.h"
#include "SplitVoxelLevel.h"
#include "../encoding/ValueCodec.h"
#include "ValueLevel.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace svx
{

struct VolumeInfo
{
  Dims dims{ 0 };
  glm::dvec3 spacing{ 1.0 };
  glm::dvec3 origin{ 0.0 };
  ScalarType scalarType = ScalarType::UInt8;
  /// The name of the converted array, given back to resampled scalars.
  std::string scalarsName = "Scalars";
  ValueCodec codec;
  FitParameters fit;

  VolumeKind kind() const { return codec.kind(); }
};

struct SplitVoxelVolume
{
  VolumeInfo info;
  /// Cells per brick edge of the build (it decides the root level).
  int brickSize = DefaultBrickSize;
  std::vector<SplitVoxelLevel> levels;
  std::vector<ValueLevel> nearest;
  std::vector<ValueLevel> linear;

  /// The split level whose cells span 2^level voxels, or null.
  const SplitVoxelLevel* splitLevel(int level) const;
  /// The pyramid level of a representation (Nearest or Linear), or null.
  const ValueLevel* valueLevel(Representation representation, int level) const;
  /// The shapes of every level held, as octreeLevels lists them.
  std::vector<LevelShape> shapes() const;
};

} // namespace svx
