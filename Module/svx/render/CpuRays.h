/**
 * @file CpuRays.h
 * @brief The CPU threads' ray loops: one ray per pixel, or image-space level of detail
 * (ImageLevels.h): rays on a grid every `step` pixels, refined level by level down to every
 * pixel where neighbouring rays differ by more than a threshold, blended bilinearly where they
 * agree. With a step no larger than the pixel tolerance, what the grid misses is detail finer
 * than the tolerance, which the cut does not promise either; edges and silhouettes get their
 * own rays where the rays around them disagree.
 */
#pragma once

#include "../Parallel.h"
#include "Camera.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

/// Where one frame's rays write: per pixel (bottom row first) premultiplied colour and
/// opacity, hit depth and hit code; per leaf of the cut, 1 once a ray entered it.
struct RayOutputs
{
  glm::vec4* rgba = nullptr;
  float* hitDepth = nullptr;
  uint16_t* hitCode = nullptr;
  uint8_t* touched = nullptr;
};

/// How a frame samples the image.
struct ImageSampling
{
  /// Pixels between the rays of the first grid (1: a ray per pixel); a power of two.
  int step = 1;
  /// A block between four rays is refined where two of its corners differ by more than this in
  /// a premultiplied colour or opacity channel (negative: everywhere).
  float threshold = 0.25f;
};

/// The largest power of two no larger than the pixel tolerance (at most 16): rays that far
/// apart lose no more than the cut at that tolerance may.
int imageStepForTolerance(float pixelTolerance);

/// One ray per pixel on the threads of `task`. With no leaf in the scene nothing is cast: the
/// outputs keep what they hold (the renderer clears them).
void castRaysOnCpu(const RenderScene& scene, const Camera& camera, const float* rayLimits, const TaskOptions& task,
  const RayOutputs& out);

/// The image sampled as `sampling` says (a ray per pixel for step 1); the same image for any
/// number of threads.
void castImageOnCpu(const RenderScene& scene, const Camera& camera, const float* rayLimits, const TaskOptions& task,
  const ImageSampling& sampling, const RayOutputs& out);

} // namespace svx
