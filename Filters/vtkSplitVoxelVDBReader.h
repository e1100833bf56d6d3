/**
 * @class vtkSplitVoxelVDBReader
 * @brief Reads one scalar grid of an OpenVDB file (.vdb) as vtkImageData.
 *
 * Float fog volumes and level sets (and double or int32 grids), chosen by GridName; by
 * default the first float grid. The image covers the grid's box: the one svx wrote it with,
 * or the bounding box of its active voxels. Voxels outside the active ones hold what OpenVDB
 * holds there (the background; inside a level set, its negative band value). The grid is
 * loaded once, sparse; only the requested update extent is made dense, so that a grid whose
 * box would not fit in memory streams into vtkSplitVoxelConverter slab by slab. The scalars
 * are floats (int32 for an int32 grid), named after the grid. A file that is not OpenVDB, a
 * grid that is missing, not scalar, empty or rotated is an error naming the problem.
 */
#ifndef vtkSplitVoxelVDBReader_h
#define vtkSplitVoxelVDBReader_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <memory>
#include <string>

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelVDBReader : public vtkImageAlgorithm
{
public:
  /// Creates a reader with no file name, of the first float grid.
  static vtkSplitVoxelVDBReader* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelVDBReader, vtkImageAlgorithm);
  /// Prints FileName and GridName.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .vdb file to read; the grid is loaded again when the name, the grid's name or the
  /// file's modification time changes. Empty (the default) is an error at the next update.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The grid to read; empty (the default) takes the file's first float grid.
  vtkSetStdStringFromCharMacro(GridName);
  vtkGetCharFromStdStringMacro(GridName);
  ///@}

  ///@{
  /// After an update (or UpdateInformation): the grid's class ("fog volume", "level set", ...)
  /// and background value; "" and 0 before.
  const char* GetGridClass() const { return this->GridClass.c_str(); }
  vtkGetMacro(Background, double);
  ///@}

  /// True when the file opens as OpenVDB and holds a grid (ParaView asks this); 0 for a null
  /// name or any other file, without an error.
  int CanReadFile(const char* fileName);

protected:
  vtkSplitVoxelVDBReader();
  ~vtkSplitVoxelVDBReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string GridName;
  std::string GridClass;
  double Background = 0.0;

private:
  vtkSplitVoxelVDBReader(const vtkSplitVoxelVDBReader&) = delete;
  void operator=(const vtkSplitVoxelVDBReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
