/**
 * @file ValueCodec.h
 * @brief How data values become the 8- or 16-bit codes that split voxels hold.
 *
 * Labels: the distinct label values, sorted, form a palette and a code is an index into it.
 * Up to 256 labels take one byte per value (a 6-byte split voxel), up to 65536 take two
 * (8 bytes); more is an error.
 *
 * Intensities: value = offset + scale * code. 8-bit types are stored exactly in one byte
 * (int8 with offset -128), 16-bit types exactly in two (int16 with offset -32768). Wider types
 * (32-bit integers, floats) map their value range linearly onto 16 bits: exact for integers
 * whose range spans at most 65536 values, quantised otherwise (isExact() tells).
 */
#pragma once

#include "../ScalarType.h"

#include <cstdint>
#include <string>
#include <vector>

namespace svx
{

enum class VolumeKind
{
  Labels,
  Intensity
};

/// "labels" or "intensity".
const char* volumeKindName(VolumeKind kind);
/// Inverse of volumeKindName; throws std::invalid_argument naming the bad value.
VolumeKind volumeKindFromName(const std::string& name);

class ValueCodec
{
public:
  /// A palette of distinct label values (sorted and deduplicated here).
  static ValueCodec forLabels(std::vector<double> labelValues);
  /// The code mapping of an intensity volume of the given type and value range.
  static ValueCodec forIntensity(ScalarType type, double minValue, double maxValue);
  /// An intensity codec given by its mapping (as stores record it).
  static ValueCodec linear(int valueBytes, double offset, double scale, bool exact);

  VolumeKind kind() const { return Kind; }
  /// Bytes per value code: 1 or 2.
  int valueBytes() const { return ValueBytes; }
  /// Number of codes in use: the palette size, or 256 / 65536 for intensities.
  int codeCount() const;
  /// True when every input value maps to a code and back without change.
  bool isExact() const { return Exact; }

  double decode(uint16_t code) const;
  /// Labels: the code of the palette entry equal to value (throws if absent).
  /// Intensities: the nearest code, clamped to the range.
  uint16_t encode(double value) const;
  /// The code that holds exactly the data value 0 (air, background), or -1 when none does.
  int zeroCode() const;

  const std::vector<double>& labelValues() const { return Labels; }
  double offset() const { return Offset; }
  double scale() const { return Scale; }

  /// A value distance expressed in codes (intensity thresholds are given in data units).
  double toCodeUnits(double valueDistance) const { return valueDistance / Scale; }

  bool operator==(const ValueCodec& other) const;

private:
  VolumeKind Kind = VolumeKind::Intensity;
  int ValueBytes = 1;
  bool Exact = true;
  std::vector<double> Labels;
  double Offset = 0.0;
  double Scale = 1.0;
};

} // namespace svx
