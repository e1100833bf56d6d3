/**
 * @file TransferFunctionFile.h
 * @brief Transfer functions for `svx render`: read from the JSON format below, or the default
 * for a volume, as a vtkVolumeProperty (so the mapper's and the tool's optics are one).
 *
 * Intensities: {"unit_distance": u, "shade": true, "color": [[x, r, g, b], ...],
 *               "opacity": [[x, a], ...]}
 * Labels:      {"unit_distance": u, "shade": true, "labels": {"<label>": [r, g, b, a], ...}}
 * a is the opacity per unit distance in VTK's sense; labels not listed are transparent.
 * Defaults: unit_distance the smallest voxel spacing, shade true. The default transfer function
 * gives labels other than 0 distinct colours at opacity 0.9, and intensities semi-transparent
 * shells: the lowest eighth of the value range hidden, soft values a faint blue haze, middle
 * values orange, the top an ivory shell. `svx render --save-tf` writes whichever it used.
 */
#pragma once

#include "svx/octree/SplitVoxelVolume.h"

#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

namespace svxtool
{

/// The volume property from a file (empty path: the default). valueRange: the smallest and
/// largest data value the volume holds. Throws CommandError naming what is wrong.
vtkSmartPointer<vtkVolumeProperty> loadTransferFunction(
  const std::string& path, const svx::VolumeInfo& info, const std::pair<double, double>& valueRange);

/// The property in the JSON format above: the colour and opacity points of an intensity
/// volume's functions, the colour and opacity at each label of a label volume.
nlohmann::json transferFunctionJson(vtkVolumeProperty* property, const svx::VolumeInfo& info);

} // namespace svxtool
