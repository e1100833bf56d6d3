/**
 * @file TransferFunctionTable.h
 * @brief Colour and extinction per value code: the optical properties a ray caster looks up.
 *
 * Opacity in VTK's sense is alpha per unit distance u; over a segment of length dt it becomes
 * 1 - (1 - alpha)^(dt / u) = 1 - exp(-tau dt) with extinction tau = -ln(1 - alpha) / u.
 * Full opacity (alpha = 1) is clamped to MaxOpacity so that tau stays finite.
 */
#pragma once

#include "../HostDevice.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace svx
{

/// Full opacity is clamped to this, so that extinction stays finite.
constexpr float MaxOpacity = 0.999999f;

/// tau = -ln(1 - alpha) / unitDistance, alpha clamped to [0, MaxOpacity].
SVX_HOSTDEV inline float extinctionFromOpacity(float alpha, float unitDistance)
{
  const float a = glm::clamp(alpha, 0.0f, MaxOpacity);
  return -std::log1p(-a) / unitDistance;
}

/// The inverse: the opacity over one unit distance of a given extinction.
SVX_HOSTDEV inline float opacityFromExtinction(float tau, float unitDistance)
{
  return -std::expm1(-tau * unitDistance);
}

/// What per-ray code needs of a table: rgb and extinction per code, and the gradient opacity
/// (vtkVolumeProperty::SetGradientOpacity: a factor of the opacity by the gradient's magnitude).
struct TransferFunctionView
{
  const glm::vec4* entries = nullptr; ///< (r, g, b, tau)
  int count = 0;
  /// Gradient opacity, absent when null: the factor at magnitudes m = i / binsPerUnit (value
  /// codes per world unit), i < gradientBins.
  const float* gradientFactors = nullptr;
  int gradientBins = 0;
  float binsPerUnit = 0.0f;
  float unitDistance = 1.0f; ///< the scalar opacity's (maximum and minimum)
  /// The length whose opacity the gradient opacity scales: VTK's mappers scale each sample's
  /// opacity, so the sample step (RenderScene::blending.step, set by the renderer).
  float gradientStep = 1.0f;

  SVX_HOSTDEV glm::vec4 lookup(uint16_t code) const { return entries[code < count ? code : count - 1]; }
  SVX_HOSTDEV bool gradientOpacity() const { return gradientFactors != nullptr; }
  /// The factor for a gradient of `magnitude` codes per world unit (1 without gradient opacity).
  SVX_HOSTDEV float gradientFactor(float magnitude) const
  {
    if (!gradientFactors)
    {
      return 1.0f;
    }
    const float bin = magnitude * binsPerUnit + 0.5f;
    return gradientFactors[bin < static_cast<float>(gradientBins - 1) ? static_cast<int>(bin) : gradientBins - 1];
  }
  /// The extinction tau with the opacity of one sample step times `factor`, as VTK's mappers
  /// scale the opacity of each sample, half a voxel long in the pictures they are compared with.
  SVX_HOSTDEV float scaledExtinction(float tau, float factor) const
  {
    return factor >= 1.0f ? tau : extinctionFromOpacity(opacityFromExtinction(tau, gradientStep) * factor, gradientStep);
  }
};

/// Which codes are visible, asked for code ranges in constant time: below[c] counts the
/// visible codes under c (count + 1 entries).
struct VisibleCodeView
{
  const uint32_t* below = nullptr;
  int count = 0;

  /// True when some code in [low, high] has extinction > 0.
  SVX_HOSTDEV bool any(uint16_t low, uint16_t high) const
  {
    const int lo = low < count ? low : count;
    const int hi = high + 1 < count ? high + 1 : count;
    return hi > lo && below[hi] > below[lo];
  }
};

class TransferFunctionTable
{
public:
  static constexpr float MaxOpacity = svx::MaxOpacity;

  static float extinctionFromOpacity(float alpha, float unitDistance)
  {
    return svx::extinctionFromOpacity(alpha, unitDistance);
  }
  static float opacityFromExtinction(float tau, float unitDistance)
  {
    return svx::opacityFromExtinction(tau, unitDistance);
  }

  void resize(int codeCount) { Entries.assign(static_cast<size_t>(codeCount), glm::vec4(0.0f)); }
  /// The scalar opacity's unit distance (maximum and minimum blending draw its opacity).
  void setUnitDistance(float unitDistance) { UnitDistance = unitDistance; }
  void set(uint16_t code, const glm::vec3& rgb, float tau) { Entries[code] = glm::vec4(rgb, tau); }
  int size() const { return static_cast<int>(Entries.size()); }
  const glm::vec4& operator[](uint16_t code) const { return Entries[code]; }
  /// Gradient opacity: factors[i] at i / binsPerUnit codes per world unit; empty: none.
  void setGradientOpacity(std::vector<float> factors, float binsPerUnit)
  {
    GradientFactors = std::move(factors);
    BinsPerUnit = binsPerUnit;
  }

  TransferFunctionView view() const
  {
    TransferFunctionView v;
    v.entries = Entries.data();
    v.count = size();
    v.unitDistance = UnitDistance;
    if (!GradientFactors.empty())
    {
      v.gradientFactors = GradientFactors.data();
      v.gradientBins = static_cast<int>(GradientFactors.size());
      v.binsPerUnit = BinsPerUnit;
    }
    return v;
  }

private:
  std::vector<glm::vec4> Entries;
  std::vector<float> GradientFactors;
  float BinsPerUnit = 0.0f;
  float UnitDistance = 1.0f;
};

} // namespace svx
