#include "VolumeInfoJson.h"

#include "../octree/LevelLayout.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace svx
{

using nlohmann::json;

namespace
{
json vectorJson(const glm::dvec3& v)
{
  return json::array({ v.x, v.y, v.z });
}

glm::dvec3 vectorFrom(const json& j)
{
  return { j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>() };
}
} // namespace

std::string volumeInfoToJson(const VolumeInfo& info)
{
  json codec = { { "value_bytes", info.codec.valueBytes() }, { "exact", info.codec.isExact() } };
  if (info.kind() == VolumeKind::Labels)
  {
    codec["labels"] = info.codec.labelValues();
  }
  else
  {
    codec["offset"] = info.codec.offset();
    codec["scale"] = info.codec.scale();
  }
  const json j = {
    { "dims", { info.dims.x, info.dims.y, info.dims.z } },
    { "spacing", vectorJson(info.spacing) },
    { "origin", vectorJson(info.origin) },
    { "scalar_type", scalarTypeName(info.scalarType) },
    { "scalars_name", info.scalarsName },
    { "kind", volumeKindName(info.kind()) },
    { "codec", codec },
    { "fit",
      { { "block", info.fit.blockSize }, { "overlap", info.fit.overlap },
        { "separation_threshold", info.fit.separationThreshold },
        { "intensity_threshold", info.fit.intensityThreshold }, { "max_iterations", info.fit.maxIterations },
        { "statistics", fitStatisticsName(info.fit.statistics) }, { "coarse_fit", coarseFitName(info.fit.coarseFit) },
        { "intensity_value", intensityValueName(info.fit.intensityValue) },
        { "plane_placement", planePlacementName(info.fit.planePlacement) } } },
  };
  return j.dump();
}

VolumeInfo volumeInfoFromJson(const std::string& text)
{
  try
  {
    const json j = json::parse(text);
    VolumeInfo info;
    const json& dims = j.at("dims");
    info.dims = Dims(dims.at(0).get<int>(), dims.at(1).get<int>(), dims.at(2).get<int>());
    info.spacing = vectorFrom(j.at("spacing"));
    info.origin = vectorFrom(j.at("origin"));
    info.scalarType = scalarTypeFromName(j.at("scalar_type").get<std::string>());
    info.scalarsName = j.value("scalars_name", std::string("Scalars"));
    const VolumeKind kind = volumeKindFromName(j.at("kind").get<std::string>());
    const json& codec = j.at("codec");
    if (kind == VolumeKind::Labels)
    {
      info.codec = ValueCodec::forLabels(codec.at("labels").get<std::vector<double>>());
    }
    else
    {
      info.codec = ValueCodec::linear(codec.at("value_bytes").get<int>(), codec.at("offset").get<double>(),
        codec.at("scale").get<double>(), codec.at("exact").get<bool>());
    }
    const json& fit = j.at("fit");
    info.fit.blockSize = fit.at("block").get<int>();
    info.fit.overlap = fit.at("overlap").get<int>();
    info.fit.separationThreshold = fit.at("separation_threshold").get<double>();
    info.fit.intensityThreshold = fit.at("intensity_threshold").get<double>();
    info.fit.maxIterations = fit.at("max_iterations").get<int>();
    // Stores written before the choice existed used the window.
    info.fit.statistics = fitStatisticsFromName(fit.value("statistics", std::string("window")));
    // ... and fitted the coarse levels to the hierarchy.
    info.fit.coarseFit = coarseFitFromName(fit.value("coarse_fit", std::string("hierarchy")));
    // ... and kept the clusters' medians.
    info.fit.intensityValue = intensityValueFromName(fit.value("intensity_value", std::string("median")));
    info.fit.planePlacement = planePlacementFromName(fit.value("plane_placement", std::string("barycentres")));
    // What a reader then trusts: a grid it can draw, a fit it can name.
    if (glm::any(glm::lessThan(info.dims, Dims(1))))
    {
      throw std::invalid_argument("dims must be at least 1");
    }
    for (int a = 0; a < 3; ++a)
    {
      if (!(info.spacing[a] > 0.0) || !std::isfinite(info.spacing[a]) || !std::isfinite(info.origin[a]))
      {
        throw std::invalid_argument("spacing must be finite and positive, origin finite");
      }
    }
    const std::string problem = info.fit.validate();
    if (!problem.empty() || levelOfBlockSize(info.fit.blockSize) < 0)
    {
      throw std::invalid_argument(problem.empty() ? "the block size is not a power of two" : problem);
    }
    return info;
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(std::string("malformed volume metadata: ") + e.what());
  }
}

} // namespace svx
