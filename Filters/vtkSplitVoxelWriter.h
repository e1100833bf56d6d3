/**
 * @class vtkSplitVoxelWriter
 * @brief Writes a vtkSplitVoxelImageData (every level it holds) to a split-voxel store.
 *
 * For an octree built in memory; vtkSplitVoxelConverter with a FileName streams into a store
 * directly. An existing store at FileName is replaced; any other file is left alone and an
 * error says so.
 */
#ifndef vtkSplitVoxelWriter_h
#define vtkSplitVoxelWriter_h

#include "vtkSplitVoxelFiltersModule.h"
#include "vtkWriter.h"

#include <string>

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelWriter : public vtkWriter
{
public:
  /// Creates a writer with no file name.
  static vtkSplitVoxelWriter* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelWriter, vtkWriter);
  /// Prints FileName.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The store to write (Write() writes it). An empty name, or an input that holds no split
  /// voxels, is an error and writes nothing.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkSplitVoxelWriter() = default;
  ~vtkSplitVoxelWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;

private:
  vtkSplitVoxelWriter(const vtkSplitVoxelWriter&) = delete;
  void operator=(const vtkSplitVoxelWriter&) = delete;
};

#endif
