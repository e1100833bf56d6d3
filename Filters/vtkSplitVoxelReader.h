/**
 * @class vtkSplitVoxelReader
 * @brief Reads a split-voxel store (written by vtkSplitVoxelConverter, vtkSplitVoxelWriter or
 * `svx convert`) as a vtkSplitVoxelImageData.
 *
 * Only the metadata is read at once; each level is read from the file when first used (by the
 * resampler, say), so that a store larger than memory can be explored a level at a time. A
 * damaged or foreign file gives an error naming the problem, and so does an incomplete one
 * unless ReadIncomplete is on: then a store that a conversion is still writing reads as what
 * it holds so far (each read a consistent state; bricks not yet written are empty), and every
 * re-execution (Modified(), ParaView's Reload Files) shows what has arrived since.
 *
 * Asked for piece i of n (the ranks of a parallel server, or UpdatePiece), it gives piece i of
 * the store split into n boxes of whole bricks, balanced by what the bricks cost a rank
 * (vtkSplitVoxelImageData::SetPieceOfVolume): each rank opens the store, reads and draws its
 * own box.
 */
#ifndef vtkSplitVoxelReader_h
#define vtkSplitVoxelReader_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <string>

class vtkSplitVoxelImageData;

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelReader : public vtkImageAlgorithm
{
public:
  /// Creates a reader with no file name that refuses incomplete stores.
  static vtkSplitVoxelReader* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelReader, vtkImageAlgorithm);
  /// Prints FileName, ReadIncomplete and StoreComplete.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The store to read. Empty (the default) is an error at the next update.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Read a store whose conversion has not finished (yet) instead of refusing it. Default off.
  vtkSetMacro(ReadIncomplete, bool);
  vtkGetMacro(ReadIncomplete, bool);
  vtkBooleanMacro(ReadIncomplete, bool);
  ///@}

  /// Whether the store was complete when last read (false before the first read).
  vtkGetMacro(StoreComplete, bool);

  /// True when the file is an SQLite file with the store's format tag (ParaView asks this).
  /// 0 for a null name, a missing, foreign or unreadable file; it never reports an error.
  int CanReadFile(const char* fileName);

  /// The output: after an update, the store's levels (only its metadata is read then), or the
  /// piece asked for; empty (no split voxels) before the first update.
  vtkSplitVoxelImageData* GetOutput();

  /// Makes the output a vtkSplitVoxelImageData (REQUEST_DATA_OBJECT, which the executive
  /// could not do by name); every other request goes to vtkImageAlgorithm.
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSplitVoxelReader();
  ~vtkSplitVoxelReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool ReadIncomplete = false;
  bool StoreComplete = false;

private:
  vtkSplitVoxelReader(const vtkSplitVoxelReader&) = delete;
  void operator=(const vtkSplitVoxelReader&) = delete;
};

#endif
