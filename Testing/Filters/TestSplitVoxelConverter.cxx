// vtkSplitVoxelConverter: geometry, levels, progress, copies, and clear errors on bad input.
#include "TestSupport.h"

#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"

#include "svx/octree/VolumeSource.h"

#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"

#include <algorithm>
#include <cmath>

namespace
{
int CountProgress(vtkSplitVoxelConverter* converter)
{
  int events = 0;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&events);
  progress->SetCallback([](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  converter->AddObserver(vtkCommand::ProgressEvent, progress);
  converter->Modified();
  converter->Update();
  return events;
}
} // namespace

int TestSplitVoxelConverter(int, char*[])
{
  // A sphere of label 3 in label 1, 41 x 30 x 25 voxels, extent starting at (5, 0, -2).
  const auto label = [](int i, int j, int k) { return std::hypot(i - 20.0, j - 15.0, k - 12.0) < 9.0 ? 3 : 1; };
  vtkSmartPointer<vtkImageData> image = svxtest::makeImage(41, 30, 25, label);
  image->SetExtent(5, 45, 0, 29, -2, 22);
  image->SetOrigin(10.0, -4.0, 2.0);
  image->SetSpacing(0.5, 0.5, 2.0);

  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputData(image);
  converter->SetKindToLabels();
  converter->SetNumberOfThreads(2);
  SVX_CHECK(CountProgress(converter) > 1);
  vtkSplitVoxelImageData* output = converter->GetOutput();
  SVX_CHECK(output && output->HasSplitVoxels());
  SVX_CHECK(output->GetDataObjectType() == VTK_IMAGE_DATA);
  SVX_CHECK(output->GetKind() == "labels");
  SVX_CHECK(output->GetNumberOfLevels() == 1);
  int levelDims[3];
  SVX_CHECK(output->GetLevelNumber(0) == 1); // cells of 2 voxels; it fits one brick, so it is the root
  output->GetLevelDimensions(1, levelDims);
  SVX_CHECK(levelDims[0] == 21 && levelDims[1] == 15 && levelDims[2] == 13);
  SVX_CHECK(output->GetLevelBytes(1) == 21 * 15 * 13 * 6);
  // Split voxels are the blocks whose own voxels hold both labels (brute force), less the few
  // whose plane misses the block.
  int mixed = 0;
  for (int bz = 0; bz < 13; ++bz)
    for (int by = 0; by < 15; ++by)
      for (int bx = 0; bx < 21; ++bx)
      {
        int inside = 0, count = 0;
        for (int k = 2 * bz; k < std::min(2 * bz + 2, 25); ++k)
          for (int j = 2 * by; j < std::min(2 * by + 2, 30); ++j)
            for (int i = 2 * bx; i < std::min(2 * bx + 2, 41); ++i)
            {
              inside += label(i, j, k) == 3;
              ++count;
            }
        mixed += inside > 0 && inside < count;
      }
  const double split = output->GetSplitFraction(1);
  const double splitCount = split * 4095;
  std::cout << "sphere at N = 2: " << splitCount << " split voxels, " << mixed << " blocks holding both labels\n";
  SVX_CHECK(splitCount <= mixed && splitCount >= 0.9 * mixed);

  // The output's index 0 is the input's first voxel, at the same place in the world.
  int extent[6];
  output->GetExtent(extent);
  SVX_CHECK(
    extent[0] == 0 && extent[1] == 40 && extent[2] == 0 && extent[3] == 29 && extent[4] == 0 && extent[5] == 24);
  double origin[3];
  output->GetOrigin(origin);
  SVX_CHECK(origin[0] == 12.5 && origin[1] == -4.0 && origin[2] == -2.0);
  const svx::VolumeInfo& info = output->GetVolumeSource()->info();
  SVX_CHECK(info.origin == glm::dvec3(12.5, -4.0, -2.0) && info.spacing == glm::dvec3(0.5, 0.5, 2.0));
  SVX_CHECK(std::string(output->GetScalarsName()) == "values");

  // Copies carry the split voxels; Initialize drops them.
  vtkNew<vtkSplitVoxelImageData> shallow;
  shallow->ShallowCopy(output);
  SVX_CHECK(shallow->HasSplitVoxels() && shallow->GetSplitFraction(1) == split);
  vtkNew<vtkSplitVoxelImageData> deep;
  deep->DeepCopy(output);
  SVX_CHECK(deep->HasSplitVoxels() && deep->GetNumberOfLevels() == 1);
  deep->Initialize();
  SVX_CHECK(!deep->HasSplitVoxels());
  vtkNew<vtkSplitVoxelImageData> fromPlain;
  fromPlain->ShallowCopy(image);
  SVX_CHECK(!fromPlain->HasSplitVoxels());

  // Changing a parameter re-executes: a block of 4 starts the octree at level 2; small bricks
  // give more levels, up to one whose grid fits a brick.
  converter->SetBlockSize(4);
  converter->SetBrickSize(4);
  converter->Update();
  SVX_CHECK(converter->GetOutput()->GetNumberOfLevels() == 3);
  SVX_CHECK(converter->GetOutput()->GetLevelNumber(0) == 2 && converter->GetOutput()->GetLevelNumber(2) == 4);
  converter->GetOutput()->GetLevelDimensions(2, levelDims);
  SVX_CHECK(levelDims[0] == 11 && levelDims[1] == 8 && levelDims[2] == 7);
  converter->GetOutput()->GetLevelDimensions(4, levelDims);
  SVX_CHECK(levelDims[0] == 3 && levelDims[1] == 2 && levelDims[2] == 2);
  SVX_CHECK(!converter->GetOutput()->HasBaselines());

  // A block size that is no power of two is refused.
  vtkNew<svxtest::ErrorCounter> blockErrors;
  converter->AddObserver(vtkCommand::ErrorEvent, blockErrors);
  converter->SetBlockSize(3);
  converter->Update();
  SVX_CHECK(blockErrors->Count > 0);

  // A three-component array is refused with a message naming the problem.
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("velocity");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(image->GetNumberOfPoints());
  vectors->FillValue(0.0);
  vtkNew<vtkImageData> bad;
  bad->SetDimensions(41, 30, 25);
  bad->GetPointData()->SetScalars(vectors);
  vtkNew<vtkSplitVoxelConverter> refusing;
  vtkNew<svxtest::ErrorCounter> errors;
  refusing->AddObserver(vtkCommand::ErrorEvent, errors);
  refusing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  refusing->SetInputData(bad);
  refusing->Update();
  SVX_CHECK(errors->Count > 0);
  SVX_CHECK(!refusing->GetOutput()->HasSplitVoxels());

  // An image without scalars is refused too.
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 4);
  refusing->SetInputData(empty);
  errors->Count = 0;
  refusing->Update();
  SVX_CHECK(errors->Count > 0);
  return 0;
}
