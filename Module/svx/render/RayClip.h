/**
 * @file RayClip.h
 * @brief What VTK's volume mappers cut away before a ray gathers anything: clipping planes
 * (vtkAbstractMapper::AddClippingPlane, a point x is kept where n . x + w >= 0 for every plane)
 * and cropping (vtkVolumeMapper::SetCropping: the six region planes cut the volume into 3 x 3 x 3
 * regions, region x + 3 y + 9 z kept where bit x + 3 y + 9 z of the flags is set, x, y, z being 0
 * below the axis's first plane, 1 between its two, 2 beyond the second). Both are in the same
 * coordinates as the scene's origin and spacing (the data's, before the vtkVolume's matrix).
 *
 * The planes keep one interval of a ray; the cropping regions cut that interval where it
 * crosses their planes into at most 7 parts, each kept or not as a whole (keptSpans: an array, so
 * that the ray's march is not a callback). Same code for the CPU
 * and the CUDA kernel; the cut leaves out the bricks they cut away whole (boxCutAway), which are
 * then never loaded.
 */
#pragma once

#include "../HostDevice.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

/// The most clipping planes a scene takes (VTK's GPU mapper takes 6).
constexpr int MaxClipPlanes = 16;

/// VTK's cropping flags that keep the whole volume (vtkVolumeMapper: 27 regions).
constexpr uint32_t AllCropRegions = (1u << 27) - 1u;

struct RayClip
{
  int planeCount = 0;
  glm::vec4 planes[MaxClipPlanes] = {}; ///< (n, w): kept where dot(n, x) + w >= 0
  bool cropping = false;
  glm::vec3 cropLo{ 0.0f }; ///< per axis the first and second region planes
  glm::vec3 cropHi{ 0.0f };
  uint32_t cropRegions = AllCropRegions; ///< bit x + 3 y + 9 z: region (x, y, z) kept

  SVX_HOSTDEV bool active() const { return planeCount > 0 || (cropping && cropRegions != AllCropRegions); }
};

/// [t0, t1] of the ray o + t d narrowed to what every clipping plane keeps (empty: t0 >= t1).
SVX_HOSTDEV inline void clipByPlanes(const RayClip& clip, const glm::vec3& o, const glm::vec3& d, float& t0, float& t1)
{
  for (int i = 0; i < clip.planeCount && t0 < t1; ++i)
  {
    const glm::vec3 n(clip.planes[i]);
    const float at = glm::dot(n, o) + clip.planes[i].w; // the plane's function at t = 0
    const float rate = glm::dot(n, d);
    if (rate == 0.0f)
    {
      if (at < 0.0f)
      {
        t1 = t0; // parallel, on the side cut away
      }
      continue;
    }
    const float crossing = -at / rate;
    if (rate > 0.0f)
    {
      t0 = glm::max(t0, crossing);
    }
    else
    {
      t1 = glm::min(t1, crossing);
    }
  }
}

/// Whether clipping or cropping cuts away all of the box [lo, hi] (false when unsure: a box
/// that every plane cuts part of may still be cut away by them together). A box that only
/// touches a plane is cut away: the brick beside a parallel server's piece, on the next piece's
/// side, is that piece's to load and draw.
SVX_HOSTDEV inline bool boxCutAway(const RayClip& clip, const glm::vec3& lo, const glm::vec3& hi)
{
  for (int i = 0; i < clip.planeCount; ++i)
  {
    // The box's corner furthest along the normal: if even it is cut away, all of the box is.
    const glm::vec3 n(clip.planes[i]);
    const glm::vec3 furthest(n.x > 0.0f ? hi.x : lo.x, n.y > 0.0f ? hi.y : lo.y, n.z > 0.0f ? hi.z : lo.z);
    if (glm::dot(n, furthest) + clip.planes[i].w <= 0.0f)
    {
      return true;
    }
  }
  if (!clip.cropping || clip.cropRegions == AllCropRegions)
  {
    return false;
  }
  // Cut away unless it meets a kept region: per axis, the thirds its extent reaches.
  int first[3], last[3];
  for (int a = 0; a < 3; ++a)
  {
    first[a] = lo[a] < clip.cropLo[a] ? 0 : (lo[a] <= clip.cropHi[a] ? 1 : 2);
    last[a] = hi[a] < clip.cropLo[a] ? 0 : (hi[a] <= clip.cropHi[a] ? 1 : 2);
  }
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y)
      for (int x = first[0]; x <= last[0]; ++x)
      {
        if ((clip.cropRegions >> (x + 3 * y + 9 * z)) & 1u)
        {
          return false;
        }
      }
  return true;
}

/// The cropping region (0 to 26) that a point lies in.
SVX_HOSTDEV inline int cropRegion(const RayClip& clip, const glm::vec3& p)
{
  int region = 0;
  int weight = 1;
  for (int a = 0; a < 3; ++a)
  {
    const int third = p[a] < clip.cropLo[a] ? 0 : (p[a] <= clip.cropHi[a] ? 1 : 2);
    region += third * weight;
    weight *= 3;
  }
  return region;
}

/// The most parts of a ray that clipping and cropping keep (the six region planes cut it into
/// at most 7, of which at most 4 are kept apart).
constexpr int MaxKeptSpans = 4;

/// The parts of [t0, t1] of the ray o + t d that clipping and cropping keep, front to back:
/// spans[2 i] to spans[2 i + 1] for i below the count returned.
SVX_HOSTDEV inline int keptSpans(
  const RayClip& clip, const glm::vec3& o, const glm::vec3& d, float t0, float t1, float* spans)
{
  clipByPlanes(clip, o, d, t0, t1);
  if (!(t0 < t1))
  {
    return 0;
  }
  if (!clip.cropping || clip.cropRegions == AllCropRegions)
  {
    spans[0] = t0;
    spans[1] = t1;
    return 1;
  }
  int count = 0;
  const auto visit = [&](float a, float b)
  {
    spans[2 * count] = a;
    spans[2 * count + 1] = b;
    ++count;
  };
  // Where the ray crosses the six region planes inside [t0, t1], in order.
  float cuts[8];
  int cutCount = 0;
  cuts[cutCount++] = t0;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0f)
    {
      continue;
    }
    for (int s = 0; s < 2; ++s)
    {
      const float t = ((s ? clip.cropHi[a] : clip.cropLo[a]) - o[a]) / d[a];
      if (t > t0 && t < t1)
      {
        // Insertion into the sorted cuts.
        int i = cutCount++;
        while (i > 1 && cuts[i - 1] > t)
        {
          cuts[i] = cuts[i - 1];
          --i;
        }
        cuts[i] = t;
      }
    }
  }
  cuts[cutCount++] = t1;
  // Each part is kept or not as the region of its middle is; neighbours kept alike are one.
  float keptFrom = 0.0f;
  bool keeping = false;
  for (int i = 0; i + 1 < cutCount; ++i)
  {
    const float a = cuts[i], b = cuts[i + 1];
    if (!(b > a))
    {
      continue;
    }
    const bool kept = (clip.cropRegions >> cropRegion(clip, o + (0.5f * (a + b)) * d)) & 1u;
    if (kept && !keeping)
    {
      keptFrom = a;
    }
    if (!kept && keeping)
    {
      visit(keptFrom, a);
    }
    keeping = kept;
  }
  if (keeping)
  {
    visit(keptFrom, t1);
  }
  return count;
}

} // namespace svx
