/**
 * @file RaySegments.h
 * @brief What every reconstruction adds to a ray: the ray in voxel space, its box spans, the
 * front-to-back accumulation of segments of constant colour and extinction
 * (alpha = 1 - exp(-tau dt)), and spans cut into samples.
 */
#pragma once

#include "../HostDevice.h"
#include "Lighting.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

struct RayResult
{
  glm::vec3 color{ 0.0f }; ///< premultiplied by alpha
  float alpha = 0.0f;
  float hitT = -1.0f;   ///< world distance where alpha reached the hit opacity, or -1
  uint16_t hitCode = 0; ///< the value code being crossed there
};

namespace raycast
{

constexpr float Infinity = 3.0e38f;

/// A ray in voxel space, p(t) = o + t d (t stays the world distance), with what the
/// traversal needs of it computed once.
struct VoxelRay
{
  glm::vec3 o;
  glm::vec3 d;
  glm::vec3 inv;        ///< 1 / d per axis; unused where d is 0
  float nudge;          ///< a step in t of 1e-4 voxel, to land inside the next cell
  glm::vec3 towardsEye; ///< the world direction back to the eye

  SVX_HOSTDEV VoxelRay(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& eye)
    : o(origin)
    , d(direction)
    , nudge(1e-4f / glm::max(glm::length(direction), 1e-12f))
    , towardsEye(eye)
  {
    for (int a = 0; a < 3; ++a)
    {
      inv[a] = d[a] != 0.0f ? 1.0f / d[a] : 0.0f;
    }
  }
};

/// t moved on by the ray's nudge, and by at least a few units in the last place of t: far from
/// the camera (t in the thousands) the nudge alone rounds back to t and the ray would stop.
SVX_HOSTDEV inline float nudged(const VoxelRay& r, float t, float scale = 1.0f)
{
  return glm::max(t + scale * r.nudge, t + glm::abs(t) * 4.0e-7f);
}

/// Entry and exit of the ray through the box [lo, hi]; empty when t0 >= t1.
SVX_HOSTDEV inline void boxSpan(const VoxelRay& r, const glm::vec3& lo, const glm::vec3& hi, float& t0, float& t1)
{
  t0 = -Infinity;
  t1 = Infinity;
  for (int a = 0; a < 3; ++a)
  {
    if (r.d[a] == 0.0f)
    {
      if (r.o[a] < lo[a] || r.o[a] > hi[a])
      {
        t0 = Infinity;
        t1 = -Infinity;
        return;
      }
      continue;
    }
    float n = (lo[a] - r.o[a]) * r.inv[a];
    float f = (hi[a] - r.o[a]) * r.inv[a];
    if (n > f)
    {
      const float s = n;
      n = f;
      f = s;
    }
    t0 = glm::max(t0, n);
    t1 = glm::min(t1, f);
  }
}

/// What a ray gathers, front to back.
struct Accumulator
{
  RayResult result;
  /// Maximum and minimum blending: the extreme code so far, once `extremeSeen`.
  uint16_t extreme = 0;
  bool extremeSeen = false;
  /// Average and additive blending: the sum of the samples' opacity times normalised value,
  /// and the samples counted (lengths over the sample step).
  float sum = 0.0f;
  float samples = 0.0f;
  /// Isosurface blending: the code of the last segment, once there is one.
  uint16_t lastCode = 0;
  bool lastSeen = false;
  /// Composite blending: the colour of the last segment added.
  glm::vec3 lastRgb{ 0.0f };

  SVX_HOSTDEV bool saturated(float limit) const { return result.alpha >= limit; }

  SVX_HOSTDEV void takeExtreme(uint16_t code, bool maximum)
  {
    if (!extremeSeen || (maximum ? code > extreme : code < extreme))
    {
      extreme = code;
      extremeSeen = true;
    }
  }
  /// A segment [t0, t1] of one code for the sums: as many samples as the step fits in it, each
  /// its opacity over the step times its normalised value.
  SVX_HOSTDEV void takeSum(const TransferFunctionView& transfer, const BlendParameters& blending, uint16_t code,
    bool average, float t0, float t1)
  {
    const float n = (t1 - t0) / blending.step;
    if (!(n > 0.0f) || (average && (code < blending.averageLow || code > blending.averageHigh)))
    {
      return;
    }
    samples += n;
    const float tau = transfer.lookup(code).a;
    if (tau > 0.0f)
    {
      sum += n * opacityFromExtinction(tau, blending.step) * static_cast<float>(code) * blending.perCode;
    }
  }
  /// A segment of one code for isosurfaces: every isovalue between the last segment's code and
  /// this one's, in the order the ray crosses them, its colour (under lightOf(), the segment's
  /// light) and opacity composited.
  template<class LightOf>
  SVX_HOSTDEV void takeCrossings(const TransferFunctionView& transfer, const BlendParameters& blending, uint16_t code,
    float t0, float hitOpacity, LightOf&& lightOf)
  {
    if (lastSeen && code != lastCode)
    {
      const float from = static_cast<float>(lastCode), to = static_cast<float>(code);
      const bool rising = to > from;
      for (int k = 0; k < blending.isoCount; ++k)
      {
        const float v = blending.isoValues[rising ? k : blending.isoCount - 1 - k];
        if (rising ? (v > from && v <= to) : (v < from && v >= to))
        {
          const uint16_t at = static_cast<uint16_t>(v + 0.5f);
          const glm::vec4 entry = transfer.lookup(at);
          // The isovalue's opacity over one unit distance, as VTK's mappers composite a crossing.
          add(lightOf().on(glm::vec3(entry)), entry.a, t0, t0 + transfer.unitDistance, at, hitOpacity);
        }
      }
    }
    lastCode = code;
    lastSeen = true;
  }
  /// The pixel of a blend other than composite. Maximum and minimum: the extreme code's colour
  /// and its opacity over one unit distance; average and additive: the gray level of the mean or
  /// the sum, opaque where the ray took samples; as VTK's mappers draw them.
  SVX_HOSTDEV void finishBlend(const TransferFunctionView& transfer, BlendMode blend)
  {
    if (blend == BlendMode::Isosurface)
    {
      return; // composited as the ray went
    }
    if (blend == BlendMode::Average || blend == BlendMode::Additive)
    {
      if (samples > 0.0f)
      {
        const float gray = glm::clamp(blend == BlendMode::Average ? sum / samples : sum, 0.0f, 1.0f);
        result.color = glm::vec3(gray);
        result.alpha = 1.0f;
      }
      return;
    }
    if (!extremeSeen)
    {
      return;
    }
    const glm::vec4 entry = transfer.lookup(extreme);
    result.alpha = opacityFromExtinction(entry.a, transfer.unitDistance);
    result.color = glm::vec3(entry) * result.alpha;
  }

  /// A segment [t0, t1] of constant extinction and colour.
  SVX_HOSTDEV void add(const glm::vec3& rgb, float tau, float t0, float t1, uint16_t code, float hitOpacity)
  {
    const float dt = t1 - t0;
    if (!(dt > 0.0f) || !(tau > 0.0f))
    {
      return;
    }
    const float transmitted = 1.0f - result.alpha;
    const float a = 1.0f - glm::exp(-tau * dt);
    if (result.hitT < 0.0f && result.alpha + transmitted * a >= hitOpacity)
    {
      // Where in the segment 1 - (1 - A) exp(-tau s) reaches the hit opacity.
      const float s = -glm::log((1.0f - hitOpacity) / transmitted) / tau;
      result.hitT = t0 + glm::clamp(s, 0.0f, dt);
      result.hitCode = code;
    }
    result.color += transmitted * a * rgb;
    result.alpha += transmitted * a;
    lastRgb = rgb;
  }
  /// A ray ended early, nearly opaque: what it still let through, up to what VTK's GPU mapper
  /// lets through where it ends its rays (one 8-bit step of the background), is taken as the
  /// last segment's colour, as if that segment went on (a ray ended at 0.99 would otherwise
  /// draw up to 1 % darker than VTK's).
  SVX_HOSTDEV void fillTail()
  {
    constexpr float VtkOpacityThreshold = 1.0f - 1.0f / 255.0f;
    if (result.alpha < VtkOpacityThreshold)
    {
      result.color += (VtkOpacityThreshold - result.alpha) * lastRgb;
      result.alpha = VtkOpacityThreshold;
    }
  }
};
/// A blend other than composite: a segment [t0, t1] of a code taken for the ray's extreme, sums
/// or isosurfaces (lightOf(): the segment's light, asked for where an isosurface is crossed);
/// composite blending: false, the caller adds the segment.
template<class LightOf>
SVX_HOSTDEV inline bool takenByBlend(
  const RenderScene& scene, uint16_t code, float t0, float t1, Accumulator& acc, LightOf&& lightOf)
{
  switch (scene.blend)
  {
    case BlendMode::Composite:
      return false;
    case BlendMode::Maximum:
    case BlendMode::Minimum:
      acc.takeExtreme(code, scene.blend == BlendMode::Maximum);
      return true;
    case BlendMode::Isosurface:
      acc.takeCrossings(scene.transfer, scene.blending, code, t0, scene.hitOpacity, lightOf);
      return true;
    default:
      acc.takeSum(scene.transfer, scene.blending, code, scene.blend == BlendMode::Average, t0, t1);
      return true;
  }
}

/// Whether a part whose values lie in [low, high] can change the ray's pixel: always, but
/// under maximum and minimum only beyond the extreme so far.
SVX_HOSTDEV inline bool canChangeExtreme(const RenderScene& scene, const Accumulator& acc, uint16_t low, uint16_t high)
{
  if (scene.blend != BlendMode::Maximum && scene.blend != BlendMode::Minimum)
  {
    return true;
  }
  return !acc.extremeSeen || (scene.blend == BlendMode::Maximum ? high > acc.extreme : low < acc.extreme);
}

/// A gradient strength that always shades fully (a plane the fit found is a boundary).
constexpr float BoundaryStrength = 3.0e38f;

/// A segment of one code, with the light worked out.
SVX_HOSTDEV inline void addLitCode(
  const RenderScene& scene, uint16_t code, const Light& light, float t0, float t1, Accumulator& acc)
{
  if (takenByBlend(scene, code, t0, t1, acc, [&] { return light; }))
  {
    return;
  }
  const glm::vec4 entry = scene.transfer.lookup(code);
  if (entry.a > 0.0f)
  {
    acc.add(light.on(glm::vec3(entry)), scene.transfer.scaledExtinction(entry.a, light.opacity), t0, t1, code,
      scene.hitOpacity);
  }
}

/// A segment of one code whose transfer function entry (rgb, extinction > 0) is at hand (the
/// caller has given the segment to a blend other than composite: takenByBlend).
SVX_HOSTDEV inline void addLitEntry(const RenderScene& scene, const glm::vec4& entry, uint16_t code, const Light& light,
  float t0, float t1, Accumulator& acc)
{
  acc.add(light.on(glm::vec3(entry)), scene.transfer.scaledExtinction(entry.a, light.opacity), t0, t1, code,
    scene.hitOpacity);
}

/// A segment of one code whose field has a voxel-space gradient (or normal) and strength.
SVX_HOSTDEV inline void addCode(const RenderScene& scene, uint16_t code, const glm::vec3& voxelGradient, float strength,
  const glm::vec3& towardsEye, float t0, float t1, Accumulator& acc)
{
  const auto lightHere = [&]
  { return lightAt(voxelGradient, strength, scene.inverseSpacing, towardsEye, scene.shading); };
  if (takenByBlend(scene, code, t0, t1, acc, lightHere))
  {
    return;
  }
  const glm::vec4 entry = scene.transfer.lookup(code);
  if (entry.a > 0.0f)
  {
    const Light light = lightHere();
    const float factor = scene.transfer.gradientOpacity()
      ? scene.transfer.gradientFactor(glm::length(voxelGradient * scene.inverseSpacing))
      : 1.0f;
    acc.add(light.on(glm::vec3(entry)), scene.transfer.scaledExtinction(entry.a, factor), t0, t1, code,
      scene.hitOpacity);
  }
}

SVX_HOSTDEV inline bool visibleCode(const RenderScene& scene, uint16_t code)
{
  return scene.visible.any(code, code);
}

SVX_HOSTDEV inline uint16_t roundedCode(float value)
{
  return static_cast<uint16_t>(glm::max(value, 0.0f) + 0.5f);
}

/// [t0, t1] in n equal parts, each taken at its middle: visit(a, b, tMiddle); stops early
/// once the ray is saturated.
template<class Visit>
SVX_HOSTDEV inline void sampleSpan(
  const RenderScene& scene, const Accumulator& acc, float t0, float t1, float step, Visit&& visit)
{
  if (!(t1 > t0))
  {
    return;
  }
  const int n = glm::max(1, static_cast<int>(glm::ceil((t1 - t0) / step)));
  const float dt = (t1 - t0) / static_cast<float>(n);
  for (int i = 0; i < n && !acc.saturated(scene.earlyTermination); ++i)
  {
    const float a = t0 + static_cast<float>(i) * dt;
    visit(a, a + dt, a + 0.5f * dt);
  }
}

} // namespace raycast
} // namespace svx
