#include "vtkSplitVoxelImageData.h"

#include "svx/SplitVoxelVolume.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSplitVoxelImageData);

vtkSplitVoxelImageData::vtkSplitVoxelImageData() = default;
vtkSplitVoxelImageData::~vtkSplitVoxelImageData() = default;

void vtkSplitVoxelImageData::SetSplitVoxelVolume(std::shared_ptr<const svx::SplitVoxelVolume> volume)
{
  this->Volume = std::move(volume);
  if (this->Volume)
  {
    const svx::VolumeInfo& info = this->Volume->info;
    this->SetExtent(0, info.dims.x - 1, 0, info.dims.y - 1, 0, info.dims.z - 1);
    this->SetSpacing(info.spacing.x, info.spacing.y, info.spacing.z);
    this->SetOrigin(info.origin.x, info.origin.y, info.origin.z);
  }
  this->Modified();
}

std::string vtkSplitVoxelImageData::GetKind() const
{
  return this->Volume ? svx::volumeKindName(this->Volume->info.kind()) : std::string();
}

int vtkSplitVoxelImageData::GetNumberOfLevels() const
{
  return this->Volume ? static_cast<int>(this->Volume->levels.size()) : 0;
}

bool vtkSplitVoxelImageData::IsLevel(int level) const
{
  return level >= 0 && level < this->GetNumberOfLevels();
}

void vtkSplitVoxelImageData::GetLevelDimensions(int level, int dims[3]) const
{
  const svx::Dims d = this->IsLevel(level) ? this->Volume->levels[level].dims : svx::Dims(0);
  dims[0] = d.x;
  dims[1] = d.y;
  dims[2] = d.z;
}

int vtkSplitVoxelImageData::GetLevelBlockSize(int level) const
{
  return this->IsLevel(level) ? this->Volume->levels[level].blockSize : 0;
}

double vtkSplitVoxelImageData::GetSplitFraction(int level) const
{
  return this->IsLevel(level) ? this->Volume->levels[level].splitFraction() : 0.0;
}

vtkIdType vtkSplitVoxelImageData::GetLevelBytes(int level) const
{
  return this->IsLevel(level)
    ? static_cast<vtkIdType>(this->Volume->levels[level].bytes(this->Volume->info.codec.valueBytes()))
    : 0;
}

void vtkSplitVoxelImageData::CopyVolumeFrom(vtkDataObject* source)
{
  if (auto* other = vtkSplitVoxelImageData::SafeDownCast(source))
  {
    this->Volume = other->Volume;
    this->ScalarsName = other->ScalarsName;
  }
  else
  {
    this->Volume.reset();
  }
}

void vtkSplitVoxelImageData::ShallowCopy(vtkDataObject* source)
{
  this->Superclass::ShallowCopy(source);
  this->CopyVolumeFrom(source);
}

void vtkSplitVoxelImageData::DeepCopy(vtkDataObject* source)
{
  this->Superclass::DeepCopy(source);
  // The levels are immutable once built, so sharing them is a faithful deep copy.
  this->CopyVolumeFrom(source);
}

void vtkSplitVoxelImageData::Initialize()
{
  this->Superclass::Initialize();
  this->Volume.reset();
}

unsigned long vtkSplitVoxelImageData::GetActualMemorySize()
{
  unsigned long kib = this->Superclass::GetActualMemorySize();
  if (this->Volume)
  {
    for (const svx::SplitVoxelLevel& level : this->Volume->levels)
    {
      kib += static_cast<unsigned long>(level.voxels.size() * sizeof(svx::SplitVoxel) / 1024);
    }
  }
  return kib;
}

vtkSplitVoxelImageData* vtkSplitVoxelImageData::GetData(vtkInformation* info)
{
  return info ? vtkSplitVoxelImageData::SafeDownCast(info->Get(DATA_OBJECT())) : nullptr;
}

vtkSplitVoxelImageData* vtkSplitVoxelImageData::GetData(vtkInformationVector* v, int i)
{
  return vtkSplitVoxelImageData::GetData(v->GetInformationObject(i));
}

void vtkSplitVoxelImageData::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kind: " << (this->Volume ? this->GetKind() : "(none)") << "\n";
  os << indent << "ScalarsName: " << this->ScalarsName << "\n";
  for (int level = 0; level < this->GetNumberOfLevels(); ++level)
  {
    int dims[3];
    this->GetLevelDimensions(level, dims);
    os << indent << "Level " << level << ": " << dims[0] << " x " << dims[1] << " x " << dims[2] << " split voxels of "
       << this->GetLevelBlockSize(level) << "^3 voxels, split fraction " << this->GetSplitFraction(level) << ", "
       << this->GetLevelBytes(level) << " bytes\n";
  }
}
