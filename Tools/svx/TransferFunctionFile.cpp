#include "TransferFunctionFile.h"

#include "Commands.h"
#include "TransferFunctionSpec.h"

#include "svx/InputFile.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace svxtool
{

namespace
{
using nlohmann::json;

double smallestSpacing(const svx::VolumeInfo& info)
{
  return std::min(info.spacing.x, std::min(info.spacing.y, info.spacing.z));
}

/// A distinct, saturated colour for the n-th label (golden-ratio hues).
void labelColour(int n, double rgb[3])
{
  const double hue = std::fmod(0.13 + 0.618033988749895 * n, 1.0) * 6.0;
  const double f = hue - std::floor(hue);
  const double v = 0.95, s = 0.65;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double table[6][3] = { { v, t, p }, { q, v, p }, { p, v, t }, { p, q, v }, { t, p, v }, { v, p, q } };
  const int i = static_cast<int>(hue) % 6;
  rgb[0] = table[i][0];
  rgb[1] = table[i][1];
  rgb[2] = table[i][2];
}

/// Labels: a point at every label of the palette, so that exact label values get exactly the
/// colour and opacity given (and unlisted labels nothing).
void setLabels(
  vtkVolumeProperty* property, const svx::VolumeInfo& info, const std::map<double, std::array<double, 4>>& given)
{
  vtkNew<vtkColorTransferFunction> colour;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (double label : info.codec.labelValues())
  {
    const auto it = given.find(label);
    const std::array<double, 4> c = it != given.end() ? it->second : std::array<double, 4>{ 0, 0, 0, 0 };
    colour->AddRGBPoint(label, c[0], c[1], c[2]);
    opacity->AddPoint(label, c[3]);
  }
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
}

vtkSmartPointer<vtkVolumeProperty> defaultProperty(const svx::VolumeInfo& info, const std::pair<double, double>& range)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacityUnitDistance(smallestSpacing(info));
  property->ShadeOn();
  if (info.kind() == svx::VolumeKind::Labels)
  {
    std::map<double, std::array<double, 4>> given;
    int n = 0;
    for (double label : info.codec.labelValues())
    {
      if (label != 0.0)
      {
        double rgb[3];
        labelColour(n++, rgb);
        given[label] = { rgb[0], rgb[1], rgb[2], 0.9 };
      }
    }
    setLabels(property, info, given);
    return property;
  }
  // Intensities: semi-transparent shells, so that what lies inside shows through what
  // surrounds it: the lowest fifth of the range (air, background) transparent, soft values a
  // faint blue haze, middle values orange, the top (bone, metal) an ivory shell.
  const double lo = range.first, span = std::max(range.second - range.first, 1e-12);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(lo, 0.2, 0.25, 0.45);
  colour->AddRGBPoint(lo + 0.2 * span, 0.45, 0.5, 0.75);
  colour->AddRGBPoint(lo + 0.3 * span, 0.95, 0.55, 0.25);
  colour->AddRGBPoint(lo + 0.6 * span, 0.95, 0.8, 0.6);
  colour->AddRGBPoint(lo + span, 1.0, 1.0, 0.95);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.12 * span, 0.0);
  opacity->AddPoint(lo + 0.2 * span, 0.004);
  opacity->AddPoint(lo + 0.3 * span, 0.06);
  opacity->AddPoint(lo + 0.6 * span, 0.06);
  opacity->AddPoint(lo + span, 0.12);
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  return property;
}

} // namespace

vtkSmartPointer<vtkVolumeProperty> loadTransferFunction(
  const std::string& path, const svx::VolumeInfo& info, const std::pair<double, double>& valueRange)
{
  if (path.empty())
  {
    return defaultProperty(info, valueRange);
  }
  if (const std::string problem = svx::inputFileProblem(path); !problem.empty())
  {
    throw CommandError{ "cannot read " + path + ": " + problem };
  }
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) > (64u << 20))
  {
    throw CommandError{ "cannot read " + path + ": larger than 64 MiB, not a transfer function" };
  }
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TransferFunctionSpec spec;
  try
  {
    spec = parseTransferFunction(text, path);
  }
  catch (const TransferFunctionError& e)
  {
    throw CommandError{ e.what() };
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacityUnitDistance(spec.unitDistance.value_or(smallestSpacing(info)));
  property->SetShade(spec.shade ? 1 : 0);
  if (spec.labels)
  {
    if (info.kind() != svx::VolumeKind::Labels)
    {
      throw CommandError{ path + ": a \"labels\" transfer function needs a label volume" };
    }
    setLabels(property, info, spec.labelColours);
    return property;
  }
  vtkNew<vtkColorTransferFunction> colour;
  for (const auto& p : spec.colour)
  {
    colour->AddRGBPoint(p[0], p[1], p[2], p[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& p : spec.opacity)
  {
    opacity->AddPoint(p[0], p[1]);
  }
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  return property;
}

json transferFunctionJson(vtkVolumeProperty* property, const svx::VolumeInfo& info)
{
  json j = { { "unit_distance", property->GetScalarOpacityUnitDistance() }, { "shade", property->GetShade() != 0 } };
  vtkColorTransferFunction* colour = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  if (info.kind() == svx::VolumeKind::Labels)
  {
    json labels = json::object();
    for (double label : info.codec.labelValues())
    {
      double rgb[3];
      colour->GetColor(label, rgb);
      const double a = opacity->GetValue(label);
      if (a > 0.0)
      {
        std::ostringstream name;
        name << label;
        labels[name.str()] = { rgb[0], rgb[1], rgb[2], a };
      }
    }
    j["labels"] = labels;
    return j;
  }
  json colours = json::array();
  for (int i = 0; i < colour->GetSize(); ++i)
  {
    double node[6];
    colour->GetNodeValue(i, node);
    colours.push_back({ node[0], node[1], node[2], node[3] });
  }
  json opacities = json::array();
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    opacities.push_back({ node[0], node[1] });
  }
  j["color"] = colours;
  j["opacity"] = opacities;
  return j;
}

} // namespace svxtool
