/**
 * @file GeneratedVolumeSource.h
 * @brief An embedded default volume as a streaming VTK source: any z range of its slices is
 * made when asked for, so that `svx convert generated:shapes:4096 ...` converts a volume larger
 * than memory or disk, in pieces too, without a file (for benchmarks and scaling trials).
 */
#pragma once

#include "svx/Volume.h"

#include "vtkImageAlgorithm.h"

#include <string>

namespace svxtool
{

class GeneratedVolumeSource : public vtkImageAlgorithm
{
public:
  static GeneratedVolumeSource* New();
  vtkTypeMacro(GeneratedVolumeSource, vtkImageAlgorithm);

  /// "shapes" or "phantom" (GeneratedVolumes.h), its voxels per axis and the phantom's noise.
  void SetVolume(const std::string& name, const svx::Dims& dims, double noise);

protected:
  GeneratedVolumeSource();
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  std::string Name = "shapes";
  svx::Dims Dims{ 1 };
  double Noise = 3.0;
};

/// `generated:NAME:SIZE` (SIZE: N or XxYxZ) names a generated volume; true when `path` does,
/// with its parts.
bool parseGeneratedName(const std::string& path, std::string& name, svx::Dims& dims);

} // namespace svxtool
