/**
 * @file vtkSplitVoxelCamera.h
 * @brief Private helper of the Rendering module, not installed: a vtkCamera as the core
 * renderer's plain camera.
 */
#ifndef vtkSplitVoxelCamera_h
#define vtkSplitVoxelCamera_h

#include "svx/render/Camera.h"

#include "vtkCamera.h"

namespace vtkSplitVoxelCamera
{

/// Position, focal point, view up and view angle (or parallel scale) of `camera`, for an image
/// of width x height pixels.
inline svx::Camera FromVTK(vtkCamera* camera, int width, int height)
{
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  svx::Camera c = svx::lookAt(glm::vec3(position[0], position[1], position[2]), glm::vec3(focal[0], focal[1], focal[2]),
    glm::vec3(up[0], up[1], up[2]), static_cast<float>(camera->GetViewAngle()), width, height);
  c.parallel = camera->GetParallelProjection() != 0;
  c.parallelScale = static_cast<float>(camera->GetParallelScale());
  return c;
}

} // namespace vtkSplitVoxelCamera

#endif
