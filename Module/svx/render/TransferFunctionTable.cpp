#include "TransferFunctionTable.h"

#include <algorithm>
#include <cmath>

namespace svx
{

float TransferFunctionTable::extinctionFromOpacity(float alpha, float unitDistance)
{
  const float a = std::clamp(alpha, 0.0f, MaxOpacity);
  return -std::log1p(-a) / unitDistance;
}

float TransferFunctionTable::opacityFromExtinction(float tau, float unitDistance)
{
  return -std::expm1(-tau * unitDistance);
}

} // namespace svx
