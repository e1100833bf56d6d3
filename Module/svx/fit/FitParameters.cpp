#include "FitParameters.h"

#include "../encoding/ValueCodec.h"

#include <cmath>
#include <stdexcept>

namespace svx
{

const char* fitStatisticsName(FitStatistics statistics)
{
  return statistics == FitStatistics::Window ? "window" : "block";
}

FitStatistics fitStatisticsFromName(const std::string& name)
{
  if (name == "window")
  {
    return FitStatistics::Window;
  }
  if (name == "block")
  {
    return FitStatistics::Block;
  }
  throw std::invalid_argument("fit statistics must be \"window\" or \"block\", got \"" + name + "\"");
}

const char* coarseFitName(CoarseFit fit)
{
  return fit == CoarseFit::Hierarchy ? "hierarchy" : "direct";
}

CoarseFit coarseFitFromName(const std::string& name)
{
  if (name == "hierarchy")
  {
    return CoarseFit::Hierarchy;
  }
  if (name == "direct")
  {
    return CoarseFit::Direct;
  }
  throw std::invalid_argument("the coarse fit must be \"hierarchy\" or \"direct\", got \"" + name + "\"");
}

const char* intensityValueName(IntensityValue value)
{
  return value == IntensityValue::Median ? "median" : "mean";
}

IntensityValue intensityValueFromName(const std::string& name)
{
  if (name == "median")
  {
    return IntensityValue::Median;
  }
  if (name == "mean")
  {
    return IntensityValue::Mean;
  }
  throw std::invalid_argument("the intensity value must be \"median\" or \"mean\", got \"" + name + "\"");
}

const char* planePlacementName(PlanePlacement placement)
{
  return placement == PlanePlacement::Barycentres ? "barycentres" : "volume";
}

PlanePlacement planePlacementFromName(const std::string& name)
{
  if (name == "barycentres")
  {
    return PlanePlacement::Barycentres;
  }
  if (name == "volume")
  {
    return PlanePlacement::Volume;
  }
  throw std::invalid_argument("the plane placement must be \"barycentres\" or \"volume\", got \"" + name + "\"");
}

FitParameters FitParameters::forKind(VolumeKind kind) const
{
  FitParameters used = *this;
  if (kind != VolumeKind::Labels)
  {
    used.coarseFit = CoarseFit::Hierarchy;
  }
  return used;
}

std::string FitParameters::validate() const
{
  if (blockSize < 1 || blockSize > 64)
  {
    return "block size must be between 1 and 64, got " + std::to_string(blockSize);
  }
  if (overlap < 0 || overlap > 8)
  {
    return "overlap must be between 0 and 8, got " + std::to_string(overlap);
  }
  if (!(separationThreshold >= 0.0) || !std::isfinite(separationThreshold))
  {
    return "separation threshold must be a finite number >= 0";
  }
  if (!(intensityThreshold >= 0.0) || !std::isfinite(intensityThreshold))
  {
    return "intensity threshold must be a finite number >= 0";
  }
  if (maxIterations < 1)
  {
    return "the 2-means iteration cap must be at least 1, got " + std::to_string(maxIterations);
  }
  if (statistics != FitStatistics::Window && statistics != FitStatistics::Block)
  {
    return "unknown fit statistics " + std::to_string(static_cast<int>(statistics));
  }
  if (coarseFit != CoarseFit::Hierarchy && coarseFit != CoarseFit::Direct)
  {
    return "unknown coarse fit " + std::to_string(static_cast<int>(coarseFit));
  }
  if (intensityValue != IntensityValue::Median && intensityValue != IntensityValue::Mean)
  {
    return "unknown intensity value " + std::to_string(static_cast<int>(intensityValue));
  }
  if (planePlacement != PlanePlacement::Barycentres && planePlacement != PlanePlacement::Volume)
  {
    return "unknown plane placement " + std::to_string(static_cast<int>(planePlacement));
  }
  return {};
}

} // namespace svx
