// libFuzzer target: the transfer-function JSON of `svx render --tf` (TransferFunctionSpec.h) on
// any text. A TransferFunctionError is its answer to bad text; a crash, a sanitizer report,
// another exception or an accepted function with a value out of its range is a finding.
#include "TransferFunctionSpec.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
void require(bool condition)
{
  if (!condition)
  {
    std::abort(); // libFuzzer keeps the input as a crash
  }
}

bool unit(double v)
{
  return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  try
  {
    const svxtool::TransferFunctionSpec spec =
      svxtool::parseTransferFunction(std::string(reinterpret_cast<const char*>(data), size), "fuzz/tf.json");
    require(!spec.unitDistance || (*spec.unitDistance > 0.0 && std::isfinite(*spec.unitDistance)));
    for (const auto& [label, c] : spec.labelColours)
    {
      require(std::isfinite(label) && unit(c[0]) && unit(c[1]) && unit(c[2]) && std::isfinite(c[3]) && c[3] >= 0.0);
    }
    require(spec.labels || (!spec.colour.empty() && !spec.opacity.empty()));
    for (const auto& p : spec.colour)
    {
      require(std::isfinite(p[0]) && unit(p[1]) && unit(p[2]) && unit(p[3]));
    }
    for (const auto& p : spec.opacity)
    {
      require(std::isfinite(p[0]) && std::isfinite(p[1]) && p[1] >= 0.0);
    }
  }
  catch (const svxtool::TransferFunctionError&)
  {
  }
  return 0;
}
