/**
 * @file ConvertVolume.h
 * @brief The conversion that `svx convert` and `svx demo` share: a streamed input to a store,
 * with timing and an optional check of what the representation kept.
 */
#pragma once

#include "svx/fit/FitParameters.h"
#include "svx/fit/SurfacePlanes.h"
#include "svx/octree/LevelLayout.h"

#include "vtkAlgorithm.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace svxtool
{

struct ConversionSettings
{
  std::string kind;      ///< "labels" or "intensity"
  std::string arrayName; ///< empty: the active scalars
  svx::FitParameters fit;
  int threads = 0;
  int brickSize = svx::DefaultBrickSize;
  bool baselines = false;
  bool force = false; ///< replace an output that is not a split-voxel store
  bool verify = false;
  bool progress = true;
  std::string inputName;        ///< names the input in messages
  std::string inputDescription; ///< tells inputs apart when resuming
  /// Labels from surfaces: the split voxels' planes from them (null: the fit's).
  std::shared_ptr<const svx::SurfacePlanes> surfacePlanes;
  /// In pieces (svx/store/StorePieces.h): this run converts piece `piece` of `pieces`. Under
  /// mpirun, with one rank per piece, the ranks merge the store too; alone, a piece waits for
  /// `svx merge`.
  int piece = 0;
  int pieces = 1;
  /// Labels: the values the volume holds, when known (no scan for them); empty: found.
  std::vector<double> labelValues;
};

/// Converts what `source` produces (a reader, streamed slab by slab) into the store at
/// `output`, resuming it when an earlier run with the same settings left it unfinished, and
/// returns the report of `svx info` with a "conversion" object added: outcome (converted,
/// resumed or up to date), seconds, threads, input_mb_per_s; with verify, agreement,
/// mean_abs_error and rms_error of the finest level against the input. A piece converted alone:
/// the report of the piece's unfinished store, with "piece" and "pieces" added.
nlohmann::json convertToStore(vtkAlgorithm* source, const std::string& output, const ConversionSettings& settings);

} // namespace svxtool
