/**
 * @file Camera.h
 * @brief A pinhole or parallel camera as plain data, and the primary ray of a pixel.
 *
 * A camera is in the volume's coordinates; or, for a volume placed in the world by a matrix that
 * is not rigid (a vtkVolume scaled or sheared), in the world's, with the affine map that takes
 * each pixel's ray into the volume's. Rays are in the volume's coordinates either way, their
 * parameter t the distance there (where VTK's mappers, too, measure the opacity's unit distance).
 */
#pragma once

#include "../HostDevice.h"

#include <glm/glm.hpp>

namespace svx
{

struct Ray
{
  glm::vec3 origin;
  glm::vec3 direction; ///< unit length
  /// The part of the ray the camera's clipping range keeps (distances along it).
  float tNear = 0.0f;
  float tFar = 3.0e38f;
};

struct Camera
{
  glm::vec3 position{ 0.0f, 0.0f, 1.0f };
  glm::vec3 forward{ 0.0f, 0.0f, -1.0f }; ///< unit view direction
  glm::vec3 up{ 0.0f, 1.0f, 0.0f };       ///< unit, orthogonal to forward
  glm::vec3 right{ 1.0f, 0.0f, 0.0f };    ///< forward x up
  float viewAngle = 30.0f;                ///< vertical, in degrees (perspective)
  bool parallel = false;
  float parallelScale = 1.0f; ///< half the view height in world units (parallel)
  int width = 1;
  int height = 1;
  /// When set, rays are taken from the world into the volume's coordinates by
  /// p -> toData p + toDataOffset.
  bool mapsRays = false;
  glm::mat3 toData{ 1.0f };
  glm::vec3 toDataOffset{ 0.0f };
  /// The clipping range, as vtkCamera's: depths along the view direction between which rays
  /// draw (rays start at the near plane and end at the far one).
  float clipNear = 0.0f;
  float clipFar = 3.0e38f;

  /// Half the view height at unit distance (perspective).
  SVX_HOSTDEV float halfHeightAtUnit() const { return glm::tan(glm::radians(viewAngle) * 0.5f); }

  /// The ray through the centre of pixel (x, y); y counts from the bottom row, as VTK's do.
  SVX_HOSTDEV Ray pixelRay(int x, int y) const;

  /// World size of one pixel at a distance along the view direction.
  SVX_HOSTDEV float pixelSizeAt(float depth) const
  {
    const float viewHeight = parallel ? 2.0f * parallelScale : 2.0f * glm::max(depth, 1e-6f) * halfHeightAtUnit();
    return viewHeight / static_cast<float>(height);
  }
};

/// The rays of a camera's pixels, with the view's constants computed once per frame.
struct PixelRays
{
  Camera camera;
  float halfHeight; ///< half the view height at unit distance (perspective)
  float aspect;

  SVX_HOSTDEV explicit PixelRays(const Camera& c)
    : camera(c)
    , halfHeight(c.halfHeightAtUnit())
    , aspect(static_cast<float>(c.width) / static_cast<float>(c.height))
  {
  }

  SVX_HOSTDEV Ray operator()(int x, int y) const
  {
    const Ray world = worldRay(x, y);
    if (!camera.mapsRays)
    {
      return world;
    }
    // Distances in the data's coordinates: the world's times the stretch along the ray.
    const glm::vec3 direction = camera.toData * world.direction;
    const float stretch = glm::length(direction);
    Ray data{ camera.toData * world.origin + camera.toDataOffset, direction / stretch };
    data.tNear = world.tNear * stretch;
    data.tFar = world.tFar * stretch;
    return data;
  }

  /// The pixel's ray in the camera's own coordinates.
  SVX_HOSTDEV Ray worldRay(int x, int y) const
  {
    const Camera& c = camera;
    const float sx = ((static_cast<float>(x) + 0.5f) / static_cast<float>(c.width)) * 2.0f - 1.0f;
    const float sy = ((static_cast<float>(y) + 0.5f) / static_cast<float>(c.height)) * 2.0f - 1.0f;
    Ray r;
    if (c.parallel)
    {
      r.origin = c.position + c.right * (sx * c.parallelScale * aspect) + c.up * (sy * c.parallelScale);
      r.direction = c.forward;
    }
    else
    {
      r.origin = c.position;
      r.direction = glm::normalize(c.forward + c.right * (sx * halfHeight * aspect) + c.up * (sy * halfHeight));
    }
    // The clipping planes are at depths along the view direction; the ray's distance to them.
    const float cosine = glm::dot(r.direction, c.forward);
    r.tNear = c.clipNear / cosine;
    r.tFar = c.clipFar < 3.0e38f ? c.clipFar / cosine : 3.0e38f;
    return r;
  }
};

SVX_HOSTDEV inline Ray Camera::pixelRay(int x, int y) const
{
  return PixelRays(*this)(x, y);
}

/// A camera in the volume's coordinates that sees about what one that maps its rays sees: for
/// choosing the cut (cell sizes against pixel sizes), exact for rigid maps and uniform scales.
inline Camera cameraInData(const Camera& c)
{
  if (!c.mapsRays)
  {
    return c;
  }
  Camera d = c;
  d.mapsRays = false;
  d.position = c.toData * c.position + c.toDataOffset;
  d.forward = glm::normalize(c.toData * c.forward);
  d.right = glm::normalize(glm::cross(d.forward, c.toData * c.up));
  d.up = glm::cross(d.right, d.forward);
  // Data units per world unit, on average over the directions.
  d.parallelScale = c.parallelScale * glm::pow(glm::abs(glm::determinant(c.toData)), 1.0f / 3.0f);
  return d;
}

/// A camera from its position, focal point and view up (orthogonalised), as VTK sets one.
inline Camera lookAt(const glm::vec3& position, const glm::vec3& focalPoint, const glm::vec3& viewUp, float viewAngle,
  int width, int height)
{
  Camera c;
  c.position = position;
  c.forward = glm::normalize(focalPoint - position);
  c.right = glm::normalize(glm::cross(c.forward, viewUp));
  c.up = glm::cross(c.right, c.forward);
  c.viewAngle = viewAngle;
  c.width = width;
  c.height = height;
  return c;
}

} // namespace svx
