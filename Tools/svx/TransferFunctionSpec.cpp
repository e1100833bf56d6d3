#include "TransferFunctionSpec.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace svxtool
{

namespace
{
using nlohmann::json;

/// Exactly N finite numbers, those from index `from` on within [lo, hi].
template<size_t N>
std::array<double, N> numbers(
  const json& j, const std::string& what, const std::string& path, size_t from, double lo, double hi)
{
  if (!j.is_array() || j.size() != N)
  {
    throw TransferFunctionError(path + ": " + what + " must be an array of " + std::to_string(N) + " numbers");
  }
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i)
  {
    if (!j[i].is_number() || !std::isfinite(j[i].get<double>()))
    {
      throw TransferFunctionError(path + ": " + what + " must hold finite numbers");
    }
    out[i] = j[i].get<double>();
    if (i >= from && (out[i] < lo || out[i] > hi))
    {
      throw TransferFunctionError(
        path + ": " + what + " has " + j[i].dump() + ", outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    }
  }
  return out;
}

double labelValue(const std::string& name, const std::string& path)
{
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(name.c_str(), &end);
  if (name.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
  {
    throw TransferFunctionError(path + ": label \"" + name + "\" is not a number");
  }
  return v;
}

const json& points(const json& j, const char* key, const std::string& path)
{
  if (!j.contains(key))
  {
    throw TransferFunctionError(path + ": the transfer function has no \"" + key + "\"");
  }
  const json& list = j.at(key);
  if (!list.is_array() || list.empty())
  {
    throw TransferFunctionError(path + ": \"" + key + "\" must be a non-empty array of points");
  }
  return list;
}
} // namespace

TransferFunctionSpec parseTransferFunction(const std::string& text, const std::string& path)
{
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::exception& e)
  {
    throw TransferFunctionError(path + ": malformed transfer function (" + std::string(e.what()) + ")");
  }
  if (!j.is_object())
  {
    throw TransferFunctionError(path + ": a transfer function is a JSON object");
  }
  TransferFunctionSpec spec;
  constexpr double Huge = 1e300;
  if (j.contains("unit_distance"))
  {
    const json& u = j.at("unit_distance");
    if (!u.is_number() || !(u.get<double>() > 0.0) || !std::isfinite(u.get<double>()))
    {
      throw TransferFunctionError(path + ": unit_distance must be a positive number");
    }
    spec.unitDistance = u.get<double>();
  }
  if (j.contains("shade"))
  {
    if (!j.at("shade").is_boolean())
    {
      throw TransferFunctionError(path + ": shade must be true or false");
    }
    spec.shade = j.at("shade").get<bool>();
  }
  if (j.contains("labels"))
  {
    const json& labels = j.at("labels");
    if (!labels.is_object())
    {
      throw TransferFunctionError(path + ": \"labels\" must map label values to [r, g, b, a]");
    }
    spec.labels = true;
    for (const auto& [name, rgba] : labels.items())
    {
      std::array<double, 4> c = numbers<4>(rgba, "label " + name, path, 0, 0.0, Huge);
      if (c[0] > 1.0 || c[1] > 1.0 || c[2] > 1.0)
      {
        throw TransferFunctionError(path + ": label " + name + " has a colour component above 1");
      }
      spec.labelColours[labelValue(name, path)] = c;
    }
    return spec;
  }
  for (const json& point : points(j, "color", path))
  {
    spec.colour.push_back(numbers<4>(point, "each color point [x, r, g, b]", path, 1, 0.0, 1.0));
  }
  for (const json& point : points(j, "opacity", path))
  {
    spec.opacity.push_back(numbers<2>(point, "each opacity point [x, a]", path, 1, 0.0, Huge));
  }
  return spec;
}

} // namespace svxtool
