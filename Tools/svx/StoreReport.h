/**
 * @file StoreReport.h
 * @brief What `svx info` and `svx convert` report, as JSON (stable key names, read by checks
 * outside the project) and as text made from the same JSON.
 */
#pragma once

#include "svx/store/Store.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

class vtkImageData;

namespace svxtool
{

/// Keys: format, file, file_bytes, schema_version, complete, dims, spacing, origin,
/// scalar_type, kind, value_bytes, label_count (labels) or codec (intensity), fit, brick_size,
/// raw_bytes; levels: one object per split-voxel level, finest first, with level, block
/// (input voxels per cell edge), dims, voxels, split_voxels, split_fraction, uniform_fraction,
/// bytes (encoded), stored_bytes (compressed), bricks, uniform_bricks, empty_bricks; octree:
/// the split levels' bytes, stored_bytes and compression_ratio against the raw input;
/// baselines: null, or nearest and linear with the same totals and their levels; progress
/// while incomplete.
nlohmann::json storeReport(const std::string& path, const svx::StoreInfo& info);

/// A plain volume file: format "image", dims, spacing, origin, scalar_type, range, kind null,
/// levels [].
nlohmann::json imageReport(const std::string& path, vtkImageData* image);

void printReport(std::ostream& out, const nlohmann::json& report);

} // namespace svxtool
