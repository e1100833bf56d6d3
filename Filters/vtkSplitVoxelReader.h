/**
 * @class vtkSplitVoxelReader
 * @brief Reads a split-voxel store (written by vtkSplitVoxelConverter, vtkSplitVoxelWriter or
 * `svx convert`) as a vtkSplitVoxelImageData.
 *
 * Only the metadata is read at once; each level is read from the file when first used (by the
 * resampler, say), so that a store larger than memory can be explored a level at a time. An
 * incomplete, damaged or foreign file gives an error naming the problem.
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
  static vtkSplitVoxelReader* New();
  vtkTypeMacro(vtkSplitVoxelReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The store to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// True when the file is an SQLite file with the store's format tag (ParaView asks this).
  int CanReadFile(const char* fileName);

  vtkSplitVoxelImageData* GetOutput();

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSplitVoxelReader();
  ~vtkSplitVoxelReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkSplitVoxelReader(const vtkSplitVoxelReader&) = delete;
  void operator=(const vtkSplitVoxelReader&) = delete;
};

#endif
