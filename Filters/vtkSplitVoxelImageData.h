/**
 * @class vtkSplitVoxelImageData
 * @brief A split-voxel volume travelling through a VTK pipeline.
 *
 * A vtkImageData whose geometry (extent, origin, spacing) is the full-resolution grid of the
 * volume it was converted from, and which carries the split-voxel levels themselves. It keeps
 * GetDataObjectType() == VTK_IMAGE_DATA, so it passes through ParaView 5.11, whose pipeline
 * cannot create unknown data-object classes by name. ShallowCopy and DeepCopy carry the levels
 * (shared: they are never modified once built).
 *
 * It holds no point arrays: vtkSplitVoxelResampler turns a level back into image scalars.
 */
#ifndef vtkSplitVoxelImageData_h
#define vtkSplitVoxelImageData_h

#include "vtkImageData.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <memory>
#include <string>

namespace svx
{
struct SplitVoxelVolume;
}

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelImageData : public vtkImageData
{
public:
  static vtkSplitVoxelImageData* New();
  vtkTypeMacro(vtkSplitVoxelImageData, vtkImageData);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when a split-voxel volume is attached.
  bool HasSplitVoxels() const { return this->Volume != nullptr; }

  ///@{
  /// What the volume holds: "labels" or "intensity" (empty when nothing is attached).
  std::string GetKind() const;
  int GetNumberOfLevels() const;
  ///@}

  ///@{
  /// Per level, finest first: split voxels per axis, input voxels per split-voxel edge, the
  /// fraction of split (non-uniform) voxels, and the encoded size in bytes.
  void GetLevelDimensions(int level, int dims[3]) const;
  int GetLevelBlockSize(int level) const;
  double GetSplitFraction(int level) const;
  vtkIdType GetLevelBytes(int level) const;
  ///@}

  /// Name given to the scalars resampled from this volume (the converted input's array name).
  vtkSetStdStringFromCharMacro(ScalarsName);
  vtkGetCharFromStdStringMacro(ScalarsName);

  void ShallowCopy(vtkDataObject* source) override;
  void DeepCopy(vtkDataObject* source) override;
  void Initialize() override;
  unsigned long GetActualMemorySize() override;

#if !defined(__VTK_WRAP__)
  /// The attached volume; the geometry is set from it.
  void SetSplitVoxelVolume(std::shared_ptr<const svx::SplitVoxelVolume> volume);
  const std::shared_ptr<const svx::SplitVoxelVolume>& GetSplitVoxelVolume() const
  {
    return this->Volume;
  }
#endif

  static vtkSplitVoxelImageData* GetData(vtkInformation* info);
  static vtkSplitVoxelImageData* GetData(vtkInformationVector* v, int i = 0);

protected:
  vtkSplitVoxelImageData();
  ~vtkSplitVoxelImageData() override;

private:
  vtkSplitVoxelImageData(const vtkSplitVoxelImageData&) = delete;
  void operator=(const vtkSplitVoxelImageData&) = delete;

  bool IsLevel(int level) const;
  void CopyVolumeFrom(vtkDataObject* source);

  std::shared_ptr<const svx::SplitVoxelVolume> Volume;
  std::string ScalarsName = "Scalars";
};

#endif
