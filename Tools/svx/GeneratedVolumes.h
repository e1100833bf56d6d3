/**
 * @file GeneratedVolumes.h
 * @brief The embedded default volumes (svx/input/Phantoms.h) as vtkImageData, or streamed into
 * a MetaImage header and raw file slab by slab, for volumes larger than memory.
 */
#pragma once

#include "svx/Volume.h"

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace svxtool
{

/// "shapes" (labels, array "labels") or "phantom" (Shepp-Logan intensities, array "density").
vtkSmartPointer<vtkImageData> generateVolume(const std::string& name, const svx::Dims& dims, double noise = 3.0);

/// Writes the volume to `path` (.mhd) and the .raw beside it, a slab of slices at a time, so
/// that its size is bounded by the disk, not by memory. Throws CommandError, leaving no file
/// behind, when a file cannot be written.
void streamGeneratedVolume(const std::string& name, const svx::Dims& dims, double noise, const std::string& path);

/// The kind each generated volume is: "labels" for shapes, "intensity" for the phantom.
std::string generatedKind(const std::string& name);

} // namespace svxtool
