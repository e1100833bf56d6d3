/**
 * @file ConvertVolume.h
 * @brief The conversion that `svx convert` and `svx demo` share: image to store, with timing
 * and an optional check of what the representation kept.
 */
#pragma once

#include "svx/FitParameters.h"
#include "svx/Reconstruction.h"
#include "svx/SplitVoxelVolume.h"

#include "vtkImageData.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace svxtool
{

struct ConversionSettings
{
  std::string kind;      ///< "labels" or "intensity"
  std::string arrayName; ///< empty: the active scalars
  svx::FitParameters fit;
  int threads = 0;
  int brickSize = 32;
  bool force = false; ///< overwrite an output that is not a split-voxel store
  bool verify = false;
  bool progress = true;
};

/// Converts `image`, writes the store to `output` and returns the report of `svx info` with a
/// "conversion" object added (seconds, threads, input_mb_per_s; agreement, mean_abs_error and
/// rms_error when verifying).
nlohmann::json convertToStore(vtkImageData* image, const std::string& output, const ConversionSettings& settings);

} // namespace svxtool
