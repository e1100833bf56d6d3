#include "vtkSplitVoxelTransferFunction.h"

#include "vtkSplitVoxelImageData.h"

#include "svx/render/TransferFunctionTable.h"
#include "svx/octree/VolumeSource.h"
#include "svx/render/RenderScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkSplitVoxelTransferFunction);

vtkSplitVoxelTransferFunction::vtkSplitVoxelTransferFunction()
  : Table(new svx::TransferFunctionTable)
{
}

vtkSplitVoxelTransferFunction::~vtkSplitVoxelTransferFunction() = default;

bool vtkSplitVoxelTransferFunction::Sample(vtkVolumeProperty* property, vtkSplitVoxelImageData* volume)
{
  if (!property)
  {
    vtkErrorMacro("no volume property to sample");
    return false;
  }
  if (!volume || !volume->HasSplitVoxels())
  {
    vtkErrorMacro("the volume holds no split voxels");
    return false;
  }
  return this->Sample(property, volume->GetVolumeSource()->info().codec);
}

bool vtkSplitVoxelTransferFunction::Sample(vtkVolumeProperty* property, const svx::ValueCodec& codec)
{
  if (!property)
  {
    vtkErrorMacro("no volume property to sample");
    return false;
  }
  const int count = codec.codeCount();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  const bool colour = property->GetColorChannels(0) == 3;
  vtkColorTransferFunction* rgb = colour ? property->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* grey = colour ? nullptr : property->GetGrayTransferFunction(0);
  const float unitDistance = static_cast<float>(property->GetScalarOpacityUnitDistance(0));

  this->Table->resize(count);
  this->Table->setUnitDistance(unitDistance);
  this->Values.resize(static_cast<size_t>(count));
  for (int code = 0; code < count; ++code)
  {
    const double value = codec.decode(static_cast<uint16_t>(code));
    this->Values[static_cast<size_t>(code)] = value;
    double c[3] = { 1, 1, 1 };
    if (rgb)
    {
      rgb->GetColor(value, c);
    }
    else if (grey)
    {
      c[0] = c[1] = c[2] = grey->GetValue(value);
    }
    const float alpha = opacity ? static_cast<float>(opacity->GetValue(value)) : 1.0f;
    this->Table->set(static_cast<uint16_t>(code), glm::vec3(c[0], c[1], c[2]),
      svx::TransferFunctionTable::extinctionFromOpacity(alpha, unitDistance));
  }
  this->SampleGradientOpacity(property, codec);
  this->Modified();
  return true;
}

void vtkSplitVoxelTransferFunction::SampleGradientOpacity(vtkVolumeProperty* property, const svx::ValueCodec& codec)
{
  // VTK's definition: the scalar opacity times the gradient opacity of the gradient's magnitude
  // (values per world unit), unless disabled; a function of 1 everywhere changes nothing.
  vtkPiecewiseFunction* gradient =
    property->GetDisableGradientOpacity(0) || codec.kind() == svx::VolumeKind::Labels ? nullptr
                                                                                    : property->GetGradientOpacity(0);
  double range[2] = { 0.0, 0.0 };
  bool ones = true;
  if (gradient && gradient->GetSize() > 0)
  {
    gradient->GetRange(range);
    for (int i = 0; i < gradient->GetSize() && ones; ++i)
    {
      double node[4];
      gradient->GetNodeValue(i, node);
      ones = node[1] >= 1.0;
    }
  }
  if (ones || !(codec.scale() > 0.0))
  {
    this->Table->setGradientOpacity({}, 0.0f);
    return;
  }
  // Bins from 0 to the function's last node (beyond it, its last value), in codes per world unit.
  constexpr int Bins = 1024;
  const double top = std::max(range[1], 1e-12);
  std::vector<float> factors(Bins);
  for (int i = 0; i < Bins; ++i)
  {
    factors[static_cast<size_t>(i)] =
      static_cast<float>(std::clamp(gradient->GetValue(top * i / (Bins - 1)), 0.0, 1.0));
  }
  this->Table->setGradientOpacity(std::move(factors), static_cast<float>((Bins - 1) * codec.scale() / top));
}

svx::Shading vtkSplitVoxelTransferFunction::GetShading(vtkVolumeProperty* property)
{
  svx::Shading shading;
  shading.enabled = property->GetShade(0) != 0;
  shading.ambient = static_cast<float>(property->GetAmbient(0));
  shading.diffuse = static_cast<float>(property->GetDiffuse(0));
  shading.specular = static_cast<float>(property->GetSpecular(0));
  shading.specularPower = static_cast<float>(property->GetSpecularPower(0));
  return shading;
}

int vtkSplitVoxelTransferFunction::GetNumberOfCodes() const
{
  return this->Table->size();
}

bool vtkSplitVoxelTransferFunction::IsCode(int code) const
{
  return code >= 0 && code < this->Table->size();
}

double vtkSplitVoxelTransferFunction::GetValue(int code) const
{
  return this->IsCode(code) ? this->Values[static_cast<size_t>(code)] : 0.0;
}

void vtkSplitVoxelTransferFunction::GetColor(int code, double rgb[3]) const
{
  const glm::vec4 entry = this->IsCode(code) ? (*this->Table)[static_cast<uint16_t>(code)] : glm::vec4(0.0f);
  rgb[0] = entry.r;
  rgb[1] = entry.g;
  rgb[2] = entry.b;
}

double vtkSplitVoxelTransferFunction::GetExtinction(int code) const
{
  return this->IsCode(code) ? (*this->Table)[static_cast<uint16_t>(code)].a : 0.0;
}

void vtkSplitVoxelTransferFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCodes: " << this->GetNumberOfCodes() << "\n";
}
