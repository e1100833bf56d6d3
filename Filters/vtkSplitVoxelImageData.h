/**
 * @class vtkSplitVoxelImageData
 * @brief A split-voxel volume travelling through a VTK pipeline.
 *
 * A vtkImageData whose geometry (extent, origin, spacing) is the full-resolution grid of the
 * volume it was converted from, and which carries the multiresolution octree: its split-voxel
 * levels and, when built, the nearest and trilinear pyramids. The levels live in memory or in
 * a store on disk, read a level at a time when asked. It keeps GetDataObjectType() ==
 * VTK_IMAGE_DATA, so it passes through ParaView 5.11, whose pipeline cannot create unknown
 * data-object classes by name; ShallowCopy and DeepCopy carry the levels (shared: they are
 * never modified once built).
 *
 * Levels are numbered as their cells: level L has cells of 2^L input voxels on a side. It holds
 * no point arrays: vtkSplitVoxelResampler turns a level back into image scalars. Its field data
 * holds a small array named as the converted scalars, with the values they take (the labels,
 * or the intensities' lowest and highest): what ParaView's colour map and opacity editors read
 * to colour the volume by that name; and, for its Information panel, "SplitVoxelLevels" and
 * "SplitFractions", one tuple of a component per split level (finest first).
 */
#ifndef vtkSplitVoxelImageData_h
#define vtkSplitVoxelImageData_h

#include "vtkImageData.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <memory>
#include <string>

namespace svx
{
class VolumeSource;
struct SplitVoxelVolume;
}

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelImageData : public vtkImageData
{
public:
  /// Creates an empty image with no split-voxel volume attached.
  static vtkSplitVoxelImageData* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelImageData, vtkImageData);
  /// Prints the image, then the kind, the store, the scalars' name and, per split level, its
  /// cells per axis, split fraction and bytes.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when a split-voxel volume is attached.
  bool HasSplitVoxels() const { return this->Source != nullptr; }

  ///@{
  /// What the volume holds: "labels" or "intensity" (empty when nothing is attached).
  std::string GetKind() const;
  /// The number of split-voxel levels, and the level number of each, finest first.
  int GetNumberOfLevels() const;
  /// The level number of split level `index` (0: the finest), -1 for an index out of range.
  int GetLevelNumber(int index) const;
  /// True when the nearest and trilinear pyramids were built too.
  bool HasBaselines() const;
  /// The store the levels are read from, or an empty string when they are in memory.
  std::string GetFileName() const;
  ///@}

  ///@{
  /// Per split level L: cells per axis, the fraction of split (non-uniform) cells, and the
  /// encoded size in bytes (6 or 8 bytes a cell). Zero for a level that does not exist.
  void GetLevelDimensions(int level, int dims[3]) const;
  double GetSplitFraction(int level) const;
  vtkIdType GetLevelBytes(int level) const;
  ///@}

  /// Name given to the scalars resampled from this volume (the converted input's array name;
  /// "Scalars" when nothing is attached).
  const char* GetScalarsName() const;

  ///@{
  /// The piece of the volume this data stands for, voxels [lo, hi): the whole volume, unless a
  /// parallel reader gave each rank a piece (vtkSplitVoxelReader under a parallel server). The
  /// extent is the piece's (none for an empty piece), and vtkSplitVoxelVolumeMapper draws only
  /// the piece's part of the volume. SetVolumeSource makes it the whole volume again.
  void SetPiece(const int lo[3], const int hi[3]);
  /// Piece `piece` of `pieces` of the volume (a rank's of a parallel server): boxes of whole
  /// bricks of its finest split level, balanced by what each brick costs a rank: a cache slot
  /// unless it holds only zeros, plus its stored bytes (svx::splitIntoPieces).
  /// Nothing changes for one piece, or a piece number out of range.
  void SetPieceOfVolume(int piece, int pieces);
  /// The piece, voxels [lo, hi): the whole volume unless SetPiece or SetPieceOfVolume chose
  /// one; all zeros when nothing is attached.
  void GetPiece(int lo[3], int hi[3]) const;
  /// True when the piece is less than the whole volume.
  bool IsPiece() const;
  /// What the mapper draws of the piece, in the data's coordinates: from its outer voxels'
  /// centres where it meets the volume's faces (VTK's bounds), to half-way between its voxels and
  /// the next piece's where it meets another piece. What a parallel server's compositing must
  /// take for the piece's bounds (its extent ends half a voxel short of its neighbour's). Empty
  /// (uninitialized) bounds for an empty piece.
  void GetPieceBounds(double bounds[6]) const;
  ///@}

  /// Copies the image as vtkImageData does, and shares the source's levels and piece; a
  /// source that is not a vtkSplitVoxelImageData leaves none attached.
  void ShallowCopy(vtkDataObject* source) override;
  /// Copies the image as vtkImageData does; the levels are shared all the same (they never
  /// change once built), with the piece.
  void DeepCopy(vtkDataObject* source) override;
  /// Empties the image as vtkImageData does, and detaches the levels and the piece.
  void Initialize() override;
  /// KiB the image takes, plus the levels held in memory; a store's levels, read when used,
  /// are not counted.
  unsigned long GetActualMemorySize() override;

#if !defined(__VTK_WRAP__)
  /// Attaches levels; the geometry is set from the volume's.
  void SetVolumeSource(std::shared_ptr<const svx::VolumeSource> source);
  /// Attaches an octree held in memory, as SetVolumeSource does; null detaches the levels.
  void SetSplitVoxelVolume(std::shared_ptr<const svx::SplitVoxelVolume> volume);
  /// The attached levels, or null.
  const std::shared_ptr<const svx::VolumeSource>& GetVolumeSource() const
  {
    return this->Source;
  }
#endif

  ///@{
  /// The vtkSplitVoxelImageData of a pipeline information object (its DATA_OBJECT), or of
  /// information object `i` of a vector; null when there is none or it is another class.
  static vtkSplitVoxelImageData* GetData(vtkInformation* info);
  static vtkSplitVoxelImageData* GetData(vtkInformationVector* v, int i = 0);
  ///@}

protected:
  vtkSplitVoxelImageData();
  ~vtkSplitVoxelImageData() override;

private:
  vtkSplitVoxelImageData(const vtkSplitVoxelImageData&) = delete;
  void operator=(const vtkSplitVoxelImageData&) = delete;

  void CopyVolumeFrom(vtkDataObject* source);

  std::shared_ptr<const svx::VolumeSource> Source;
  bool HasPiece = false;
  int PieceLo[3] = { 0, 0, 0 };
  int PieceHi[3] = { 0, 0, 0 };
};

#endif
