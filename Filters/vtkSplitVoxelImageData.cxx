#include "vtkSplitVoxelImageData.h"

#include "vtkMath.h"

#include <algorithm>

#include "svx/octree/Pieces.h"
#include "svx/octree/VolumeSource.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSplitVoxelImageData);

vtkSplitVoxelImageData::vtkSplitVoxelImageData() = default;
vtkSplitVoxelImageData::~vtkSplitVoxelImageData() = default;

namespace
{
/// The name of the array of a volume's values: its scalars', and never none (ParaView's data
/// information cannot gather an unnamed array across ranks).
const char* valuesName(const svx::VolumeInfo& info)
{
  return info.scalarsName.empty() ? "values" : info.scalarsName.c_str();
}

/// The values a volume's scalars take: its labels, or its intensities' range, in a small array
/// named as the scalars.
vtkSmartPointer<vtkDoubleArray> valuesOf(const svx::VolumeInfo& info)
{
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName(valuesName(info));
  if (info.kind() == svx::VolumeKind::Labels)
  {
    for (double label : info.codec.labelValues())
    {
      values->InsertNextValue(label);
    }
  }
  else
  {
    values->InsertNextValue(info.codec.decode(0));
    values->InsertNextValue(info.codec.decode(static_cast<uint16_t>(info.codec.codeCount() - 1)));
  }
  return values;
}

/// The field arrays that show the levels in ParaView's Information panel: one tuple, a
/// component per split level (finest first), of the level numbers and of the split fractions.
constexpr const char* LevelsArray = "SplitVoxelLevels";
constexpr const char* FractionsArray = "SplitFractions";

void addLevelArrays(vtkFieldData* fields, const svx::VolumeSource& source)
{
  const std::vector<int> levels = source.splitLevels();
  if (levels.empty())
  {
    return;
  }
  auto numbers = vtkSmartPointer<vtkIntArray>::New();
  auto fractions = vtkSmartPointer<vtkDoubleArray>::New();
  numbers->SetName(LevelsArray);
  fractions->SetName(FractionsArray);
  numbers->SetNumberOfComponents(static_cast<int>(levels.size()));
  fractions->SetNumberOfComponents(static_cast<int>(levels.size()));
  numbers->SetNumberOfTuples(1);
  fractions->SetNumberOfTuples(1);
  for (size_t i = 0; i < levels.size(); ++i)
  {
    const std::string name = "level " + std::to_string(levels[i]);
    const svx::LevelSummary* level = source.find(svx::Representation::Split, levels[i]);
    numbers->SetComponentName(static_cast<vtkIdType>(i), name.c_str());
    fractions->SetComponentName(static_cast<vtkIdType>(i), name.c_str());
    numbers->SetTypedComponent(0, static_cast<int>(i), levels[i]);
    fractions->SetTypedComponent(0, static_cast<int>(i), level ? level->splitFraction() : 0.0);
  }
  fields->AddArray(numbers);
  fields->AddArray(fractions);
}
} // namespace

void vtkSplitVoxelImageData::SetVolumeSource(std::shared_ptr<const svx::VolumeSource> source)
{
  if (this->Source)
  {
    this->GetFieldData()->RemoveArray(valuesName(this->Source->info()));
    this->GetFieldData()->RemoveArray(LevelsArray);
    this->GetFieldData()->RemoveArray(FractionsArray);
  }
  this->Source = std::move(source);
  this->HasPiece = false;
  if (this->Source)
  {
    const svx::VolumeInfo& info = this->Source->info();
    this->SetExtent(0, info.dims.x - 1, 0, info.dims.y - 1, 0, info.dims.z - 1);
    this->SetSpacing(info.spacing.x, info.spacing.y, info.spacing.z);
    this->SetOrigin(info.origin.x, info.origin.y, info.origin.z);
    this->GetFieldData()->AddArray(valuesOf(info));
    addLevelArrays(this->GetFieldData(), *this->Source);
  }
  this->Modified();
}

void vtkSplitVoxelImageData::SetSplitVoxelVolume(std::shared_ptr<const svx::SplitVoxelVolume> volume)
{
  this->SetVolumeSource(volume ? svx::memorySource(std::move(volume)) : nullptr);
}

void vtkSplitVoxelImageData::SetPiece(const int lo[3], const int hi[3])
{
  this->HasPiece = true;
  bool empty = false;
  for (int a = 0; a < 3; ++a)
  {
    this->PieceLo[a] = lo[a];
    this->PieceHi[a] = hi[a];
    empty = empty || hi[a] <= lo[a];
  }
  if (empty)
  {
    this->SetExtent(0, -1, 0, -1, 0, -1);
  }
  else
  {
    this->SetExtent(lo[0], hi[0] - 1, lo[1], hi[1] - 1, lo[2], hi[2] - 1);
  }
  this->Modified();
}

void vtkSplitVoxelImageData::SetPieceOfVolume(int piece, int pieces)
{
  const svx::VolumeSource* source = this->GetVolumeSource().get();
  if (!source || pieces < 2 || piece < 0 || piece >= pieces)
  {
    return;
  }
  const std::vector<int> levels = source->splitLevels();
  const int finest = levels.empty() ? 0 : levels.front();
  const std::vector<size_t> bytes = source->brickBytes(svx::Representation::Split, finest);
  const std::vector<std::pair<uint16_t, uint16_t>> ranges = source->brickRanges(svx::Representation::Split, finest);
  const int zero = source->info().codec.zeroCode();
  const svx::Dims dims = source->info().dims;
  const int brickVoxels = source->brickSize() << finest;
  // What a brick costs a rank: a slot of the brick cache unless it holds only zeros (air, drawn
  // as nothing), plus its stored bytes to decode. An empty brick counts as a little: it is
  // read and skipped.
  std::vector<double> weights(svx::voxelCount(svx::blockGridDims(dims, brickVoxels)), 64.0);
  for (size_t i = 0; i < weights.size() && i < ranges.size(); ++i)
  {
    const bool empty = ranges[i].first == zero && ranges[i].second == zero;
    weights[i] = empty ? 64.0 : 65536.0 + (i < bytes.size() ? static_cast<double>(bytes[i]) : 0.0);
  }
  const svx::VoxelBox box = svx::splitIntoPieces(dims, brickVoxels, weights, pieces)[static_cast<size_t>(piece)];
  const int lo[3] = { box.lo.x, box.lo.y, box.lo.z };
  const int hi[3] = { box.hi.x, box.hi.y, box.hi.z };
  this->SetPiece(lo, hi);
}

void vtkSplitVoxelImageData::GetPiece(int lo[3], int hi[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = this->HasPiece ? this->PieceLo[a] : 0;
    hi[a] = this->HasPiece ? this->PieceHi[a] : (this->Source ? this->Source->info().dims[a] : 0);
  }
}

void vtkSplitVoxelImageData::GetPieceBounds(double bounds[6]) const
{
  int lo[3], hi[3];
  this->GetPiece(lo, hi);
  if (!this->Source || hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2])
  {
    vtkMath::UninitializeBounds(bounds);
    return;
  }
  const svx::VolumeInfo& info = this->Source->info();
  for (int a = 0; a < 3; ++a)
  {
    const double first = lo[a] == 0 ? 0.0 : lo[a] - 0.5;
    const double last = hi[a] == info.dims[a] ? info.dims[a] - 1.0 : hi[a] - 0.5;
    bounds[2 * a] = info.origin[a] + first * info.spacing[a];
    bounds[2 * a + 1] = info.origin[a] + last * info.spacing[a];
  }
}

bool vtkSplitVoxelImageData::IsPiece() const
{
  if (!this->HasPiece || !this->Source)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (this->PieceLo[a] != 0 || this->PieceHi[a] != this->Source->info().dims[a])
    {
      return true;
    }
  }
  return false;
}

std::string vtkSplitVoxelImageData::GetKind() const
{
  return this->Source ? svx::volumeKindName(this->Source->info().kind()) : std::string();
}

int vtkSplitVoxelImageData::GetNumberOfLevels() const
{
  return this->Source ? static_cast<int>(this->Source->splitLevels().size()) : 0;
}

int vtkSplitVoxelImageData::GetLevelNumber(int index) const
{
  const std::vector<int> levels = this->Source ? this->Source->splitLevels() : std::vector<int>();
  return index >= 0 && index < static_cast<int>(levels.size()) ? levels[static_cast<size_t>(index)] : -1;
}

bool vtkSplitVoxelImageData::HasBaselines() const
{
  return this->Source && this->Source->find(svx::Representation::Nearest, 0) != nullptr;
}

const char* vtkSplitVoxelImageData::GetScalarsName() const
{
  return this->Source ? this->Source->info().scalarsName.c_str() : "Scalars";
}

std::string vtkSplitVoxelImageData::GetFileName() const
{
  return this->Source ? this->Source->fileName() : std::string();
}

void vtkSplitVoxelImageData::GetLevelDimensions(int level, int dims[3]) const
{
  const svx::LevelSummary* l = this->Source ? this->Source->find(svx::Representation::Split, level) : nullptr;
  const svx::Dims d = l ? l->dims : svx::Dims(0);
  dims[0] = d.x;
  dims[1] = d.y;
  dims[2] = d.z;
}

double vtkSplitVoxelImageData::GetSplitFraction(int level) const
{
  const svx::LevelSummary* l = this->Source ? this->Source->find(svx::Representation::Split, level) : nullptr;
  return l ? l->splitFraction() : 0.0;
}

vtkIdType vtkSplitVoxelImageData::GetLevelBytes(int level) const
{
  const svx::LevelSummary* l = this->Source ? this->Source->find(svx::Representation::Split, level) : nullptr;
  return l ? static_cast<vtkIdType>(l->cells() * (4 + 2 * this->Source->info().codec.valueBytes())) : 0;
}

void vtkSplitVoxelImageData::CopyVolumeFrom(vtkDataObject* source)
{
  if (auto* other = vtkSplitVoxelImageData::SafeDownCast(source))
  {
    this->Source = other->Source;
    this->HasPiece = other->HasPiece;
    std::copy(other->PieceLo, other->PieceLo + 3, this->PieceLo);
    std::copy(other->PieceHi, other->PieceHi + 3, this->PieceHi);
  }
  else
  {
    this->Source.reset();
    this->HasPiece = false;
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
  this->Source.reset();
  this->HasPiece = false;
}

unsigned long vtkSplitVoxelImageData::GetActualMemorySize()
{
  unsigned long kib = this->Superclass::GetActualMemorySize();
  if (this->Source && this->Source->fileName().empty())
  {
    for (const svx::LevelSummary& level : this->Source->levels())
    {
      const size_t cell = level.representation == svx::Representation::Split ? sizeof(svx::SplitVoxel) : 2;
      kib += static_cast<unsigned long>(level.cells() * cell / 1024);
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
  os << indent << "Kind: " << (this->Source ? this->GetKind() : "(none)") << "\n";
  os << indent << "FileName: " << this->GetFileName() << "\n";
  os << indent << "ScalarsName: " << this->GetScalarsName() << "\n";
  for (int i = 0; i < this->GetNumberOfLevels(); ++i)
  {
    const int level = this->GetLevelNumber(i);
    int dims[3];
    this->GetLevelDimensions(level, dims);
    os << indent << "Level " << level << ": " << dims[0] << " x " << dims[1] << " x " << dims[2]
       << " split voxels, split fraction " << this->GetSplitFraction(level) << ", " << this->GetLevelBytes(level)
       << " bytes\n";
  }
}
