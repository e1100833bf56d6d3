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

#include <cstdint>
#include <vector>

namespace svx
{

/// What per-ray code needs of a table: rgb and extinction per code.
struct TransferFunctionView
{
  const glm::vec4* entries = nullptr; ///< (r, g, b, tau)
  int count = 0;

  SVX_HOSTDEV glm::vec4 lookup(uint16_t code) const { return entries[code < count ? code : count - 1]; }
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
  static constexpr float MaxOpacity = 0.999999f;

  /// tau = -ln(1 - alpha) / unitDistance, alpha clamped to [0, MaxOpacity].
  static float extinctionFromOpacity(float alpha, float unitDistance);
  /// The inverse: the opacity over one unit distance of a given extinction.
  static float opacityFromExtinction(float tau, float unitDistance);

  void resize(int codeCount) { Entries.assign(static_cast<size_t>(codeCount), glm::vec4(0.0f)); }
  void set(uint16_t code, const glm::vec3& rgb, float tau) { Entries[code] = glm::vec4(rgb, tau); }
  int size() const { return static_cast<int>(Entries.size()); }
  const glm::vec4& operator[](uint16_t code) const { return Entries[code]; }

  TransferFunctionView view() const { return { Entries.data(), size() }; }

private:
  std::vector<glm::vec4> Entries;
};

} // namespace svx
