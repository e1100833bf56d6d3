// vtkSplitVoxelTransferFunction: opacity per unit distance becomes extinction, and label
// volumes are sampled at their exact label values.
#include "TestSupport.h"

#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <cmath>

int TestSplitVoxelTransferFunction(int, char*[])
{
  // Labels 0, 10 and 20.
  vtkSmartPointer<vtkImageData> image =
    svxtest::makeImage(8, 8, 8, [](int i, int j, int) { return i < 3 ? 0 : (j < 4 ? 10 : 20); });
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputData(image);
  converter->SetKindToLabels();
  converter->Update();

  // A ramp between labels 10 and 20: a table for labels must not see values in between.
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(10.0, 0.5);
  opacity->AddPoint(20.0, 1.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(20.0, 1.0, 0.5, 0.25);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetScalarOpacityUnitDistance(2.0);

  vtkNew<vtkSplitVoxelTransferFunction> table;
  SVX_CHECK(table->Sample(property, converter->GetOutput()));
  SVX_CHECK(table->GetNumberOfCodes() == 3);
  SVX_CHECK(table->GetValue(0) == 0.0 && table->GetValue(1) == 10.0 && table->GetValue(2) == 20.0);
  SVX_CHECK(table->GetExtinction(0) == 0.0);
  // alpha 0.5 per 2 units: tau = -ln(0.5) / 2.
  SVX_CHECK(std::abs(table->GetExtinction(1) - std::log(2.0) / 2.0) < 1e-6);
  // Full opacity is clamped to a finite extinction that still absorbs all but 1e-6.
  SVX_CHECK(std::isfinite(table->GetExtinction(2)));
  SVX_CHECK(std::abs(std::exp(-table->GetExtinction(2) * 2.0) - 1e-6) < 1e-7);
  double rgb[3];
  table->GetColor(1, rgb);
  SVX_CHECK(std::abs(rgb[0] - 0.5) < 1e-6 && std::abs(rgb[1] - 0.25) < 1e-6);

  // Nothing to sample: a clear failure, not a crash.
  vtkNew<vtkSplitVoxelImageData> empty;
  vtkNew<svxtest::ErrorCounter> errors;
  table->AddObserver(vtkCommand::ErrorEvent, errors);
  SVX_CHECK(!table->Sample(property, empty));
  SVX_CHECK(!table->Sample(nullptr, converter->GetOutput()));
  SVX_CHECK(errors->Count == 2);
  return 0;
}
