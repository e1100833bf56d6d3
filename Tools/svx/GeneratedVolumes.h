/**
 * @file GeneratedVolumes.h
 * @brief The embedded default volumes (svx/Phantoms.h) as vtkImageData.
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

/// The kind each generated volume is: "labels" for shapes, "intensity" for the phantom.
std::string generatedKind(const std::string& name);

} // namespace svxtool
