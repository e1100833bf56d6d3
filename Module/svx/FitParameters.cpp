#include "FitParameters.h"

#include <cmath>

namespace svx
{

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
  return {};
}

} // namespace svx
