// vtkSplitVoxelResampler: the sharp values come back at the input voxels, in the input's
// type, at the right place in the world, and finer sampling follows the planes.
#include "TestSupport.h"

#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelResampler.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkShortArray.h"

#include <cmath>

int TestSplitVoxelResampler(int, char*[])
{
  // An oblique planar boundary between intensities 40 and 200: split voxels hold it exactly
  // enough that nearly every voxel comes back equal, by brute-force comparison.
  const auto side = [](double x, double y, double z) { return 0.42 * x + 0.61 * y + 0.67 * z > 21.0; };
  vtkSmartPointer<vtkImageData> image =
    svxtest::makeImage(36, 34, 30, [&](int i, int j, int k) { return side(i + 0.5, j + 0.5, k + 0.5) ? 200 : 40; });
  image->SetOrigin(1.0, 2.0, 3.0);
  image->SetSpacing(1.0, 2.0, 0.5);
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputData(image);
  converter->SetKindToIntensity();
  vtkNew<vtkSplitVoxelResampler> resampler;
  resampler->SetInputConnection(converter->GetOutputPort());
  resampler->Update();
  vtkImageData* back = resampler->GetOutput();
  vtkDataArray* values = back->GetPointData()->GetScalars();
  SVX_CHECK(values && values->GetDataType() == VTK_UNSIGNED_CHAR);
  SVX_CHECK(std::string(values->GetName()) == "values");
  SVX_CHECK(back->GetNumberOfPoints() == image->GetNumberOfPoints());
  double origin[3], spacing[3];
  back->GetOrigin(origin);
  back->GetSpacing(spacing);
  SVX_CHECK(origin[0] == 1.0 && origin[1] == 2.0 && origin[2] == 3.0);
  SVX_CHECK(spacing[0] == 1.0 && spacing[1] == 2.0 && spacing[2] == 0.5);
  vtkDataArray* input = image->GetPointData()->GetScalars();
  vtkIdType equal = 0;
  for (vtkIdType i = 0; i < input->GetNumberOfTuples(); ++i)
  {
    equal += input->GetTuple1(i) == values->GetTuple1(i);
  }
  const double agreement = static_cast<double>(equal) / static_cast<double>(input->GetNumberOfTuples());
  std::cout << "oblique plane, rate 1: " << agreement << " of the voxels equal\n";
  SVX_CHECK(agreement > 0.99);

  // Rate 3: sample (a, b, c) sits at ((a, b, c) + 0.5) / 3 voxels, i.e. the first voxel's
  // centre moves back by a third of a voxel; nearly every sample follows the true boundary.
  resampler->SetSamplingRate(3);
  resampler->Update();
  back = resampler->GetOutput();
  int dims[3];
  back->GetDimensions(dims);
  SVX_CHECK(dims[0] == 108 && dims[1] == 102 && dims[2] == 90);
  back->GetOrigin(origin);
  back->GetSpacing(spacing);
  SVX_CHECK(std::abs(origin[0] - (1.0 - 1.0 / 3.0)) < 1e-12 && std::abs(spacing[1] - 2.0 / 3.0) < 1e-12);
  values = back->GetPointData()->GetScalars();
  vtkIdType agree = 0;
  vtkIdType id = 0;
  for (int c = 0; c < dims[2]; ++c)
    for (int b = 0; b < dims[1]; ++b)
      for (int a = 0; a < dims[0]; ++a)
      {
        const bool high = side((a + 0.5) / 3.0, (b + 0.5) / 3.0, (c + 0.5) / 3.0);
        agree += (values->GetTuple1(id++) == 200) == high;
      }
  const double fine = static_cast<double>(agree) / static_cast<double>(id);
  std::cout << "oblique plane, rate 3: " << fine << " of the samples on the right side\n";
  SVX_CHECK(fine > 0.99);

  // A requested sub-extent holds exactly the samples of the whole output there.
  vtkNew<vtkImageData> whole;
  whole->DeepCopy(back);
  const int region[6] = { 10, 20, 5, 9, 30, 33 };
  vtkNew<vtkSplitVoxelResampler> closeUp;
  closeUp->SetInputConnection(converter->GetOutputPort());
  closeUp->SetSamplingRate(3);
  closeUp->UpdateExtent(region);
  vtkImageData* part = closeUp->GetOutput();
  SVX_CHECK(part->GetNumberOfPoints() == 11 * 5 * 4);
  for (int c = region[4]; c <= region[5]; ++c)
    for (int b = region[2]; b <= region[3]; ++b)
      for (int a = region[0]; a <= region[1]; ++a)
      {
        SVX_CHECK(part->GetScalarComponentAsDouble(a, b, c, 0) == whole->GetScalarComponentAsDouble(a, b, c, 0));
      }

  // Signed 16-bit intensities come back as signed 16-bit values.
  vtkNew<vtkShortArray> hu;
  hu->SetName("hu");
  hu->SetNumberOfTuples(16 * 16 * 16);
  for (vtkIdType i = 0; i < hu->GetNumberOfTuples(); ++i)
  {
    hu->SetValue(i, (i % 16) < 8 ? -1000 : 700);
  }
  vtkNew<vtkImageData> ct;
  ct->SetDimensions(16, 16, 16);
  ct->GetPointData()->SetScalars(hu);
  converter->SetInputData(ct);
  resampler->SetSamplingRate(1);
  resampler->Update();
  values = resampler->GetOutput()->GetPointData()->GetScalars();
  SVX_CHECK(values->GetDataType() == VTK_SHORT);
  SVX_CHECK(values->GetRange()[0] == -1000 && values->GetRange()[1] == 700);
  for (vtkIdType i = 0; i < hu->GetNumberOfTuples(); ++i)
  {
    SVX_CHECK(values->GetTuple1(i) == hu->GetValue(i));
  }

  // A level that does not exist, or an input without split voxels, is an error.
  vtkNew<svxtest::ErrorCounter> errors;
  resampler->AddObserver(vtkCommand::ErrorEvent, errors);
  resampler->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  resampler->SetLevel(3);
  resampler->Update();
  SVX_CHECK(errors->Count > 0);
  vtkNew<vtkSplitVoxelResampler> plain;
  vtkNew<svxtest::ErrorCounter> plainErrors;
  plain->AddObserver(vtkCommand::ErrorEvent, plainErrors);
  plain->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, plainErrors);
  plain->SetInputData(image);
  plain->Update();
  SVX_CHECK(plainErrors->Count > 0);
  return 0;
}
