/**
 * @file VolumeInfoJson.h
 * @brief VolumeInfo to and from the JSON text that stores keep in their metadata.
 */
#pragma once

#include "../octree/SplitVoxelVolume.h"

#include <string>

namespace svx
{

std::string volumeInfoToJson(const VolumeInfo& info);
/// Throws std::runtime_error naming the missing or malformed field.
VolumeInfo volumeInfoFromJson(const std::string& text);

} // namespace svx
