// RenderVolume: reads a volume, converts it into split voxels and renders it with
// vtkSplitVoxelVolumeMapper, in a window you can turn with the mouse, or offscreen into a PNG.
//
//   RenderVolume VOLUME [--labels] [--offscreen OUT.png]
//
// VOLUME: a .vti, .mha or .mhd file. --labels: a label volume (each label its own colour, the
// background 0 clear); otherwise intensities, drawn as semi-transparent shells.
#include <vtkSplitVoxelConverter.h>
#include <vtkSplitVoxelVolumeMapper.h>

#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLImageDataReader.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
bool endsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// Labels: a colour of its own for each value of the range, 0 clear. Intensities: a grey ramp,
// clear in the lowest fifth of the range, then shells of growing opacity.
void setTransferFunctions(vtkVolumeProperty* property, const double range[2], bool labels)
{
  vtkNew<vtkColorTransferFunction> colours;
  vtkNew<vtkPiecewiseFunction> opacity;
  if (labels)
  {
    for (int label = static_cast<int>(range[0]); label <= static_cast<int>(range[1]); ++label)
    {
      colours->AddHSVPoint(label, (label * 0.618034) - static_cast<int>(label * 0.618034), 0.7, 0.95);
      opacity->AddPoint(label, label == 0 ? 0.0 : 0.8);
    }
  }
  else
  {
    const double low = range[0], span = range[1] - range[0];
    colours->AddRGBPoint(low, 0.2, 0.2, 0.25);
    colours->AddRGBPoint(low + span, 1.0, 0.95, 0.85);
    opacity->AddPoint(low, 0.0);
    opacity->AddPoint(low + 0.2 * span, 0.0);
    opacity->AddPoint(low + 0.5 * span, 0.05);
    opacity->AddPoint(low + span, 0.6);
    property->ShadeOn();
  }
  property->SetColor(colours);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
}
}

int main(int argc, char* argv[])
{
  std::string volumeFile, pngFile;
  bool labels = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--labels")
      labels = true;
    else if (argument == "--offscreen" && i + 1 < argc)
      pngFile = argv[++i];
    else if (volumeFile.empty() && argument.rfind("--", 0) != 0)
      volumeFile = argument;
    else
    {
      std::cerr << "usage: " << argv[0] << " VOLUME [--labels] [--offscreen OUT.png]\n";
      return 2;
    }
  }
  if (volumeFile.empty())
  {
    std::cerr << "usage: " << argv[0] << " VOLUME [--labels] [--offscreen OUT.png]\n";
    return 2;
  }
  // Debian's VTK draws through X, offscreen too: without a display it would abort.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::cerr << argv[0] << ": no X display (DISPLAY is not set); VTK draws through X even offscreen: run it under "
              << "xvfb-run -a\n";
    return 1;
  }

  // 1. Read the volume.
  vtkSmartPointer<vtkAlgorithm> reader;
  if (endsWith(volumeFile, ".vti"))
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(volumeFile.c_str());
    reader = xml;
  }
  else if (endsWith(volumeFile, ".mha") || endsWith(volumeFile, ".mhd"))
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(volumeFile.c_str());
    reader = meta;
  }
  else
  {
    std::cerr << volumeFile << ": not a .vti, .mha or .mhd file\n";
    return 1;
  }
  reader->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    std::cerr << volumeFile << ": no scalars to render\n";
    return 1;
  }
  double range[2];
  scalars->GetRange(range);

  // 2. Convert it into a split-voxel octree (in memory; SetFileName streams it into a store).
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputConnection(reader->GetOutputPort());
  if (labels)
    converter->SetKindToLabels();
  else
    converter->SetKindToIntensity();

  // 3. Render it with VTK's own transfer functions.
  vtkNew<vtkSplitVoxelVolumeMapper> mapper;
  mapper->SetInputConnection(converter->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  setTransferFunctions(volume->GetProperty(), range, labels);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(400, 300);

  if (!pngFile.empty())
  {
    window->SetOffScreenRendering(1);
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(pngFile.c_str());
    writer->Write();
    std::cout << "wrote " << pngFile << "\n";
    return 0;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  interactor->Start();
  return 0;
}
