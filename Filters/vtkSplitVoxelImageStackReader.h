/**
 * @class vtkSplitVoxelImageStackReader
 * @brief Reads a stack of 2-D images (TIFF or PNG slices, one per z) as vtkImageData, through
 * OpenImageIO.
 *
 * FileName names the stack: a folder (its .tif, .tiff and .png files, in the natural order of
 * their names), a printf pattern such as "scan/slice_%04d.tif" (the matching files, whose
 * numbers must follow one another), or one TIFF file whose pages are the slices. Every slice
 * must have the first one's size, one channel and its pixel type (8, 16 or 32-bit integers, or
 * floats; half floats read as floats). Only the slices of the requested update extent are read,
 * so vtkSplitVoxelConverter streams a stack larger than memory. Rows are as VTK's own image
 * readers give them (y = 0 the bottom row).
 * A stack with no slices, a gap, or a slice that differs from the first is an error naming it.
 */
#ifndef vtkSplitVoxelImageStackReader_h
#define vtkSplitVoxelImageStackReader_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <memory>
#include <string>

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelImageStackReader : public vtkImageAlgorithm
{
public:
  /// Creates a reader with no file name, spacing 1 1 1 and origin 0 0 0.
  static vtkSplitVoxelImageStackReader* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelImageStackReader, vtkImageAlgorithm);
  /// Prints FileName, DataSpacing and DataOrigin.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The stack: a folder of slices, a pattern with %d, or a multi-page TIFF. The stack is
  /// opened again when the name, or the modification time of the file or its folder, changes;
  /// an empty name or a stack that cannot be opened is an error at the next update.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The voxel spacing (image files rarely say it). Default 1 1 1.
  vtkSetVector3Macro(DataSpacing, double);
  vtkGetVector3Macro(DataSpacing, double);
  ///@}

  ///@{
  /// The centre of the first voxel. Default 0 0 0.
  vtkSetVector3Macro(DataOrigin, double);
  vtkGetVector3Macro(DataOrigin, double);
  ///@}

  /// After an update (or UpdateInformation): how many slices the stack has; 0 before, or when
  /// the stack could not be opened.
  int GetNumberOfSlices() const;

protected:
  vtkSplitVoxelImageStackReader();
  ~vtkSplitVoxelImageStackReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  double DataSpacing[3] = { 1.0, 1.0, 1.0 };
  double DataOrigin[3] = { 0.0, 0.0, 0.0 };

private:
  vtkSplitVoxelImageStackReader(const vtkSplitVoxelImageStackReader&) = delete;
  void operator=(const vtkSplitVoxelImageStackReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
