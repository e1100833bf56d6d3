/**
 * @file VolumeFiles.h
 * @brief Reading and writing volumes with VTK's readers and writers, chosen by extension, with
 * VTK's error messages turned into CommandError.
 */
#pragma once

#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace svxtool
{

/// Routes VTK's error and warning text through svx, so that a failing reader gives one clear
/// message instead of VTK's multi-line report.
void captureVtkMessages();

/// The extensions readVolume takes, for help texts.
const char* volumeExtensions();

/// A reader for .vti, .mha/.mhd, .nii/.nii.gz, .nrrd/.nhdr, legacy .vtk image files or
/// OpenVDB .vdb files (the grid named `grid`, or the first float grid), with its information
/// read (dimensions, type) but no voxels yet: downstream filters stream it.
vtkSmartPointer<vtkAlgorithm> openVolume(const std::string& path, const std::string& grid = "");

/// Reads the whole volume (of a .vdb, the grid named `grid`, or the first float grid).
vtkSmartPointer<vtkImageData> readVolume(const std::string& path, const std::string& grid = "");

/// What identifies an input file for resuming: its absolute path, size and modification time.
std::string describeFile(const std::string& path);

/// Writes .vti, .mha/.mhd or .nii/.nii.gz.
void writeVolume(const std::string& path, vtkImageData* image);

/// Throws CommandError with the VTK error text collected since the last call, if any.
void throwIfVtkFailed(const std::string& what);

} // namespace svxtool
