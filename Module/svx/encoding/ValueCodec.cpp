#include "ValueCodec.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace svx
{

const char* volumeKindName(VolumeKind kind)
{
  return kind == VolumeKind::Labels ? "labels" : "intensity";
}

VolumeKind volumeKindFromName(const std::string& name)
{
  if (name == "labels")
  {
    return VolumeKind::Labels;
  }
  if (name == "intensity")
  {
    return VolumeKind::Intensity;
  }
  throw std::invalid_argument("unknown volume kind '" + name + "' (expected labels or intensity)");
}

ValueCodec ValueCodec::forLabels(std::vector<double> labelValues)
{
  std::sort(labelValues.begin(), labelValues.end());
  labelValues.erase(std::unique(labelValues.begin(), labelValues.end()), labelValues.end());
  if (labelValues.empty())
  {
    throw std::invalid_argument("a label volume needs at least one label");
  }
  if (labelValues.size() > 65536)
  {
    throw std::invalid_argument(
      "a label volume may hold at most 65536 distinct labels, this one has " + std::to_string(labelValues.size()));
  }
  ValueCodec codec;
  codec.Kind = VolumeKind::Labels;
  codec.ValueBytes = labelValues.size() <= 256 ? 1 : 2;
  codec.Labels = std::move(labelValues);
  return codec;
}

ValueCodec ValueCodec::linear(int valueBytes, double offset, double scale, bool exact)
{
  if ((valueBytes != 1 && valueBytes != 2) || !std::isfinite(offset) || !(scale > 0.0) || !std::isfinite(scale))
  {
    throw std::invalid_argument("an intensity mapping needs 1 or 2 value bytes and a finite scale > 0");
  }
  ValueCodec codec;
  codec.Kind = VolumeKind::Intensity;
  codec.ValueBytes = valueBytes;
  codec.Offset = offset;
  codec.Scale = scale;
  codec.Exact = exact;
  return codec;
}

ValueCodec ValueCodec::forIntensity(ScalarType type, double minValue, double maxValue)
{
  switch (type)
  {
    case ScalarType::UInt8:
      return linear(1, 0.0, 1.0, true);
    case ScalarType::Int8:
      return linear(1, -128.0, 1.0, true);
    case ScalarType::UInt16:
      return linear(2, 0.0, 1.0, true);
    case ScalarType::Int16:
      return linear(2, -32768.0, 1.0, true);
    default:
      break;
  }
  if (!(minValue <= maxValue) || !std::isfinite(minValue) || !std::isfinite(maxValue))
  {
    throw std::invalid_argument("intensity range must be finite with min <= max");
  }
  const double span = maxValue - minValue;
  if ((isIntegerType(type) && span <= 65535.0) || span == 0.0)
  {
    return linear(2, minValue, 1.0, true);
  }
  return linear(2, minValue, span / 65535.0, false);
}

int ValueCodec::codeCount() const
{
  if (Kind == VolumeKind::Labels)
  {
    return static_cast<int>(Labels.size());
  }
  return ValueBytes == 1 ? 256 : 65536;
}

double ValueCodec::decode(uint16_t code) const
{
  if (Kind == VolumeKind::Labels)
  {
    return Labels[std::min<size_t>(code, Labels.size() - 1)];
  }
  return Offset + Scale * static_cast<double>(code);
}

uint16_t ValueCodec::encode(double value) const
{
  if (Kind == VolumeKind::Labels)
  {
    const auto it = std::lower_bound(Labels.begin(), Labels.end(), value);
    if (it == Labels.end() || *it != value)
    {
      throw std::invalid_argument("value " + std::to_string(value) + " is not in the label palette");
    }
    return static_cast<uint16_t>(it - Labels.begin());
  }
  const double code = std::round((value - Offset) / Scale);
  const double maxCode = ValueBytes == 1 ? 255.0 : 65535.0;
  return static_cast<uint16_t>(std::clamp(code, 0.0, maxCode));
}

bool ValueCodec::operator==(const ValueCodec& o) const
{
  return Kind == o.Kind && ValueBytes == o.ValueBytes && Exact == o.Exact && Labels == o.Labels && Offset == o.Offset &&
    Scale == o.Scale;
}

int ValueCodec::zeroCode() const
{
  if (Kind == VolumeKind::Labels)
  {
    const auto it = std::find(Labels.begin(), Labels.end(), 0.0);
    return it == Labels.end() ? -1 : static_cast<int>(it - Labels.begin());
  }
  const double code = -Offset / Scale;
  return code >= 0.0 && code == std::floor(code) && code < codeCount() ? static_cast<int>(code) : -1;
}

} // namespace svx
