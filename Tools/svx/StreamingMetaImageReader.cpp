#include "StreamingMetaImageReader.h"

#include "vtkSplitVoxelScalarTypes.h"

namespace svxtool
{

vtkSmartPointer<vtkImageReader> streamingMetaImageReader(const svx::VolumeHeader& header)
{
  auto reader = vtkSmartPointer<vtkImageReader>::New();
  reader->SetFileName(header.dataFile.c_str());
  // HeaderSize -1: the voxels end the file, which vtkImageReader assumes when given no size.
  if (header.dataOffset >= 0)
  {
    reader->SetHeaderSize(static_cast<unsigned long>(header.dataOffset));
  }
  reader->SetFileDimensionality(3);
  reader->SetDataScalarType(vtkSplitVoxelScalarTypes::ToVTK(header.type));
  reader->SetNumberOfScalarComponents(1);
  reader->SetDataExtent(0, static_cast<int>(header.dims[0]) - 1, 0, static_cast<int>(header.dims[1]) - 1, 0,
    static_cast<int>(header.dims[2]) - 1);
  // MetaImage stores rows bottom-up, as VTK does.
  reader->SetFileLowerLeft(1);
  reader->SetDataSpacing(header.spacing[0], header.spacing[1], header.spacing[2]);
  reader->SetDataOrigin(header.origin[0], header.origin[1], header.origin[2]);
  if (header.bigEndian)
  {
    reader->SetDataByteOrderToBigEndian();
  }
  else
  {
    reader->SetDataByteOrderToLittleEndian();
  }
  reader->GetOutput(); // creates the output port's data object
  return reader;
}

} // namespace svxtool
