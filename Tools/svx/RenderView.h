/**
 * @file RenderView.h
 * @brief What `svx render` does, for it and for `svx demo`: open a store (or convert a volume in
 * memory), set the camera as VTK would, sample the transfer function, render with the CPU
 * reference ray caster or on a CUDA device, write the image (and id map).
 */
#pragma once

#include "svx/render/Renderer.h"

#include <nlohmann/json.hpp>

#include <string>

namespace svxtool
{

struct RenderRequest
{
  std::string input;
  std::string grid; ///< of a .vdb input: the grid (empty: the first float grid)
  std::string output;
  int width = 800;
  int height = 600;
  std::string mode = "split";            ///< split, nearest or linear
  std::string blend = "composite";       ///< composite, maximum, minimum, average or additive
  std::string reconstruction = "smooth"; ///< split mode: smooth or constant
  std::string shading = "gradient";      ///< split mode: gradient, planes or paper
  double edgeWidth = svx::Reconstruction{}.edgeWidth;
  double samplesPerCell = svx::Reconstruction{}.samplesPerCell;
  int imageStep = svx::RenderSettings{}.imageStep;
  double imageThreshold = svx::RenderSettings{}.imageThreshold;
  double fullShadingGradient = -1.0; ///< data units per voxel; negative: chosen for the volume
  double tolerance = 1.0;
  int level = -1; ///< -1: chosen by tolerance
  bool inputLevel = true; ///< split levels: the input level beneath them where the store keeps it
  double azimuth = 0.0;
  double elevation = 0.0;
  double zoom = 1.0;
  std::string transferFunction;     ///< JSON file, or empty for the default
  std::string saveTransferFunction; ///< where to write the transfer function used, or empty
  std::string idMap;
  int frames = 0;
  int threads = 0;
  std::string kind = "intensity"; ///< for a volume input
  int budget = 0;                 ///< MiB for the brick cache; 0: the default
  /// Frames do not wait for the disk: the first view is drawn again as bricks arrive until its
  /// cut is complete, and the orbit's frames draw what is resident.
  bool progressive = false;
  std::string backend = "auto"; ///< auto, cpu or cuda
  int deviceBudget = 0;         ///< MiB for the device's brick pool; 0: the default
};

/// Renders and writes the files; returns the report of `svx render --json`. Throws
/// CommandError on bad input.
nlohmann::json renderToFiles(const RenderRequest& request);

/// The default view of a store (800 x 600, default transfer function) into an image.
nlohmann::json renderDefaultView(const std::string& input, const std::string& image, int threads);

} // namespace svxtool
