// vtkSplitVoxelVolumeMapper in a real OpenGL window: an opaque quad cuts through an opaque box,
// so each is in front of the other on one side of the cut; the displayed image equals the
// headless one; interaction coarsens the cut and the still frame refines it again.
#include "TestSupport.h"

#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <vector>

namespace
{
constexpr int Width = 301; // odd on purpose: no pixel centre on the axis
constexpr int Height = 300;
constexpr double Scale = 30.0; // parallel scale: world units per half height
constexpr double Centre = 23.5;
// The box holds voxels 8..39, so its faces lie half-way between centres.
constexpr double BoxLow = 7.5, BoxHigh = 39.5;
// The quad spans x in [QuadX0, QuadX1], y in [QuadY0, QuadY1], at height z = quadZ(x).
constexpr double QuadX0 = -10.0, QuadX1 = 58.0, QuadY0 = 14.0, QuadY1 = 30.0;
double quadZ(double x)
{
  return Centre - 2.0 * (x - Centre);
}

/// The world point at a pixel's centre, for the parallel camera looking down -Z.
void pixelWorld(int px, int py, double& x, double& y)
{
  const double perPixel = 2.0 * Scale / Height;
  x = Centre + (px + 0.5 - 0.5 * Width) * perPixel;
  y = Centre + (py + 0.5 - 0.5 * Height) * perPixel;
}

enum class Seen
{
  Background,
  Box,
  Quad,
  Unsure
};

/// What the pixel shows, with a margin of 1.5 units around every edge.
Seen expected(int px, int py)
{
  double x, y;
  pixelWorld(px, py, x, y);
  constexpr double margin = 1.5;
  auto near = [&](double v, double edge) { return std::abs(v - edge) < margin; };
  if (near(x, BoxLow) || near(x, BoxHigh) || near(y, BoxLow) || near(y, BoxHigh) || near(x, QuadX0) ||
    near(x, QuadX1) || near(y, QuadY0) || near(y, QuadY1))
  {
    return Seen::Unsure;
  }
  const bool inBox = x > BoxLow && x < BoxHigh && y > BoxLow && y < BoxHigh;
  const bool inQuad = x > QuadX0 && x < QuadX1 && y > QuadY0 && y < QuadY1;
  if (inBox && inQuad)
  {
    // Seen from +Z the box starts at its top face; the quad wins where it is above it.
    if (std::abs(quadZ(x) - BoxHigh) < 2.0 * margin)
    {
      return Seen::Unsure;
    }
    return quadZ(x) > BoxHigh ? Seen::Quad : Seen::Box;
  }
  return inQuad ? Seen::Quad : inBox ? Seen::Box : Seen::Background;
}

/// The window's RGB pixels, bottom row first.
std::vector<unsigned char> readPixels(vtkRenderWindow* window)
{
  unsigned char* data = window->GetPixelData(0, 0, Width - 1, Height - 1, 0, 0);
  std::vector<unsigned char> pixels(data, data + static_cast<size_t>(Width) * Height * 3);
  delete[] data;
  return pixels;
}

bool colourIs(const unsigned char* rgb, double r, double g, double b)
{
  return std::abs(rgb[0] - 255.0 * r) < 26.0 && std::abs(rgb[1] - 255.0 * g) < 26.0 &&
    std::abs(rgb[2] - 255.0 * b) < 26.0;
}
} // namespace

int TestSplitVoxelVolumeMapper(int, char*[])
{
  // Label 200 in the box, 0 around it; a plain vtkImageData, converted by the mapper.
  vtkSmartPointer<vtkImageData> image = svxtest::makeImage(48, 48, 48,
    [](int i, int j, int k)
    {
      auto in = [](int v) { return v >= 8 && v < 40; };
      return in(i) && in(j) && in(k) ? 200 : 0;
    });
  vtkNew<vtkSplitVoxelVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetInputKind(vtkSplitVoxelVolumeMapper::LABELS);

  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(200.0, 1.0, 0.0, 0.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(200.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->ShadeOff();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(QuadX0, QuadY0, quadZ(QuadX0));
  plane->SetPoint1(QuadX1, QuadY0, quadZ(QuadX1));
  plane->SetPoint2(QuadX0, QuadY1, quadZ(QuadX0));
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> quad;
  quad->SetMapper(planeMapper);
  quad->GetProperty()->SetColor(0.0, 1.0, 0.0);
  quad->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->AddActor(quad);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(Scale);
  camera->SetFocalPoint(Centre, Centre, Centre);
  camera->SetPosition(Centre, Centre, Centre + 200.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange(-100.0, 150.0, -100.0, 150.0, -100.0, 150.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->SetSize(Width, Height);
  window->Render();

  std::vector<unsigned char> pixels = readPixels(window);
  int counted[3] = { 0, 0, 0 };
  int wrong = 0;
  for (int py = 0; py < Height; ++py)
  {
    for (int px = 0; px < Width; ++px)
    {
      const unsigned char* rgb = &pixels[3 * (static_cast<size_t>(py) * Width + px)];
      const Seen seen = expected(px, py);
      bool ok = true;
      switch (seen)
      {
        case Seen::Background:
          ok = colourIs(rgb, 0, 0, 0);
          break;
        case Seen::Box:
          ok = colourIs(rgb, 1, 0, 0);
          break;
        case Seen::Quad:
          ok = colourIs(rgb, 0, 1, 0);
          break;
        case Seen::Unsure:
          continue;
      }
      ++counted[static_cast<int>(seen)];
      if (!ok && ++wrong <= 5)
      {
        std::cerr << "pixel " << px << "," << py << " shows " << int(rgb[0]) << "," << int(rgb[1]) << "," << int(rgb[2])
                  << "\n";
      }
    }
  }
  std::cerr << "background " << counted[0] << ", box " << counted[1] << ", quad " << counted[2] << " pixels, " << wrong
            << " wrong\n";
  SVX_CHECK(wrong == 0);
  SVX_CHECK(counted[0] > 1000 && counted[1] > 1000 && counted[2] > 1000);

  // Without the quad, the window shows what RenderToImage computes, as VTK's display helper
  // draws it: its texture spans texel centres 0.5 to n - 0.5 over the n pixels, linearly filtered.
  quad->VisibilityOff();
  window->Render();
  pixels = readPixels(window);
  vtkNew<vtkImageData> headless;
  SVX_CHECK(mapper->RenderToImage(renderer, volume, Width, Height, headless));
  vtkFloatArray* rgba = vtkFloatArray::SafeDownCast(headless->GetPointData()->GetArray("RGBA"));
  SVX_CHECK(rgba && rgba->GetNumberOfTuples() == Width * Height);
  auto displayed = [&](int px, int py, int c)
  {
    const double tx = (px + 0.5) * (Width - 1) / Width, ty = (py + 0.5) * (Height - 1) / Height;
    const int x0 = static_cast<int>(tx), y0 = static_cast<int>(ty);
    const int x1 = std::min(x0 + 1, Width - 1), y1 = std::min(y0 + 1, Height - 1);
    const double fx = tx - x0, fy = ty - y0;
    auto at = [&](int x, int y) { return rgba->GetComponent(static_cast<vtkIdType>(y) * Width + x, c); };
    return 255.0 *
      ((1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) + fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1)));
  };
  double largest = 0.0;
  for (int py = 0; py < Height; ++py)
  {
    for (int px = 0; px < Width; ++px)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double shown = pixels[3 * (static_cast<size_t>(py) * Width + px) + c];
        largest = std::max(largest, std::abs(shown - displayed(px, py, c)));
      }
    }
  }
  std::cerr << "largest difference between the window and RenderToImage: " << largest << "\n";
  SVX_CHECK(largest <= 3.0);

  // Interaction: a high desired update rate coarsens the cut; the still frame refines it. The
  // converter's output goes in as it is, in bricks of 8 cells so that levels 1 to 3 are bricks of
  // their own. A cell of level L spans 5 * 2^L pixels here: 12 pixels give level 1, four times
  // that level 3.
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputData(image);
  converter->SetKindToLabels();
  converter->SetBrickSize(8);
  mapper->SetInputConnection(converter->GetOutputPort());
  mapper->SetPixelTolerance(12.0);
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  const vtkIdType stillCells = mapper->GetLastCutCells();
  SVX_CHECK(mapper->GetLastPixelTolerance() == 12.0);
  window->SetDesiredUpdateRate(30.0);
  window->Render();
  SVX_CHECK(mapper->GetLastPixelTolerance() == 12.0 * mapper->GetInteractiveToleranceFactor());
  std::cerr << "cut cells: still " << stillCells << ", interacting " << mapper->GetLastCutCells() << "\n";
  SVX_CHECK(mapper->GetLastCutCells() < stillCells);
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  SVX_CHECK(mapper->GetLastCutCells() == stillCells);

  // No input: a clear error, no crash.
  vtkNew<vtkSplitVoxelVolumeMapper> empty;
  vtkNew<svxtest::ErrorCounter> errors;
  empty->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkImageData> unused;
  SVX_CHECK(!empty->RenderToImage(renderer, volume, 8, 8, unused));
  SVX_CHECK(errors->Count == 1);
  return 0;
}
