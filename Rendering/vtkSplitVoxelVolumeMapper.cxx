#include "vtkSplitVoxelVolumeMapper.h"

#include "vtkSplitVoxelCamera.h"
#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelTransferFunction.h"

#include "svx/cuda/BackendChoice.h"
#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRayCastImageDisplayHelper.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSplitVoxelVolumeMapper);

struct vtkSplitVoxelVolumeMapper::Internals
{
  // A plain vtkImageData input, converted once.
  vtkNew<vtkSplitVoxelConverter> Converter;
  vtkSmartPointer<vtkSplitVoxelImageData> Converted;
  vtkMTimeType ConvertedAt = 0;
  std::string ConvertedArray; ///< the point array converted ("": the active scalars)
  bool ConvertedCells = false;  ///< ... of the cell data (a value per cell, at its centre)
  bool DrawsCells = false;      ///< the input rendered now is a conversion of cell data
  // The renderer of the current volume, and the transfer function sampled for it.
  std::shared_ptr<const svx::VolumeSource> Source;
  std::unique_ptr<svx::Renderer> Renderer;
  int RendererBackend = -1; ///< the Backend it was made for
  std::string LastBackend;
  vtkNew<vtkSplitVoxelTransferFunction> Transfer;
  vtkVolumeProperty* SampledProperty = nullptr;
  vtkMTimeType SampledAt = 0;
  vtkNew<vtkOpenGLRayCastImageDisplayHelper> Display;
  std::vector<float> Depths;
  std::vector<float> RayLimits;
  std::vector<unsigned char> Pixels;
  // Progressive frames: the interactor's timer that asks for the next one.
  vtkWeakPointer<vtkRenderWindowInteractor> TimerInteractor;
  unsigned long TimerObserver = 0;
  int TimerId = -1;
  bool WarnedCoarsened = false;
  size_t BudgetAt = 0;
};

namespace
{
/// A point or a direction through a 4x4 matrix.
/// m p (p itself where m is null).
glm::dvec3 transformPoint(vtkMatrix4x4* m, const glm::dvec3& p, double w = 1.0)
{
  if (!m)
  {
    return p;
  }
  double in[4] = { p.x, p.y, p.z, w };
  double out[4];
  m->MultiplyPoint(in, out);
  const double scale = w != 0.0 && out[3] != 0.0 ? 1.0 / out[3] : 1.0;
  return glm::dvec3(out[0], out[1], out[2]) * scale;
}

/// Whether a matrix only moves and turns (its linear part orthonormal, no perspective).
bool isRigid(vtkMatrix4x4* m)
{
  constexpr double Tolerance = 1e-6;
  for (int i = 0; i < 3; ++i)
  {
    if (std::abs(m->GetElement(3, i)) > Tolerance)
    {
      return false;
    }
    for (int j = 0; j < 3; ++j)
    {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        dot += m->GetElement(k, i) * m->GetElement(k, j);
      }
      if (std::abs(dot - (i == j ? 1.0 : 0.0)) > Tolerance)
      {
        return false;
      }
    }
  }
  return std::abs(m->GetElement(3, 3) - 1.0) <= Tolerance;
}

/// The renderer's lights that are on, as VTK's mappers take them: a headlight along each ray;
/// the others directional, from the light's position towards its focal point, into the data's
/// coordinates, with the half vector towards the eye; intensity times the mean of its colour.
void setLights(vtkRenderer* ren, const svx::Camera& rays, vtkMatrix4x4* toData, svx::Shading& shading)
{
  shading.lightCount = 0;
  vtkCamera* camera = ren->GetActiveCamera();
  const svx::Camera inData = svx::cameraInData(rays);
  const glm::vec3 towardsEye = -inData.forward;
  vtkLightCollection* lights = ren->GetLights();
  // A renderer that has not drawn yet makes its headlight when it does (RenderToImage first).
  vtkNew<vtkLight> headlight;
  const bool automatic = lights->GetNumberOfItems() == 0 && ren->GetAutomaticLightCreation();
  headlight->SetLightTypeToHeadlight();
  lights->InitTraversal();
  for (vtkLight* light = automatic ? headlight.Get() : lights->GetNextItem(); light;
       light = automatic ? nullptr : lights->GetNextItem())
  {
    if (!light->GetSwitch() || shading.lightCount >= svx::MaxLights)
    {
      continue;
    }
    double position[3], focal[3];
    if (light->LightTypeIsHeadlight())
    {
      camera->GetPosition(position);
      camera->GetFocalPoint(focal);
    }
    else
    {
      light->GetTransformedPosition(position);
      light->GetTransformedFocalPoint(focal);
    }
    const glm::dvec3 world(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
    const glm::vec3 data(transformPoint(toData, world, 0.0));
    if (!(glm::dot(data, data) > 0.0f))
    {
      continue;
    }
    double colour[3];
    light->GetDiffuseColor(colour);
    svx::DirectionalLight& l = shading.lights[shading.lightCount++];
    l.alongRay = light->LightTypeIsHeadlight();
    l.towardsLight = glm::normalize(data);
    const glm::vec3 half = l.towardsLight + towardsEye;
    l.halfway = glm::dot(half, half) > 0.0f ? glm::normalize(half) : l.towardsLight;
    l.intensity = static_cast<float>(light->GetIntensity() * (colour[0] + colour[1] + colour[2]) / 3.0);
  }
}

/// A world clipping plane in the data's coordinates (toWorld: the vtkVolume's matrix), as the
/// core takes it: kept where dot(n, x) + w >= 0, n . (x - origin) >= 0 in VTK's terms.
glm::vec4 planeInData(vtkPlane* plane, vtkMatrix4x4* toWorld, vtkMatrix4x4* toData)
{
  double n[3], o[3];
  plane->GetNormal(n);
  plane->GetOrigin(o);
  // A normal is covariant: into the data's coordinates by the transpose of data-to-world.
  glm::dvec3 normal(0.0);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      normal[i] += toWorld->GetElement(j, i) * n[j];
    }
  }
  const glm::dvec3 origin = transformPoint(toData, glm::dvec3(o[0], o[1], o[2]));
  return glm::vec4(glm::vec3(normal), static_cast<float>(-glm::dot(normal, origin)));
}
} // namespace

vtkSplitVoxelVolumeMapper::vtkSplitVoxelVolumeMapper()
  : Internal(new Internals)
{
  // The core's defaults.
  const svx::RenderSettings settings;
  this->ImageSampleThreshold = settings.imageThreshold;
  this->InteractiveImageSampleThreshold = settings.interactiveImageThreshold;
  const svx::Reconstruction defaults;
  this->SplitReconstruction = static_cast<int>(defaults.split);
  this->SplitShading = static_cast<int>(defaults.shading);
  this->EdgeWidth = defaults.edgeWidth;
  this->SamplesPerCell = defaults.samplesPerCell;
  this->MemoryBudget = static_cast<int>(svx::defaultMemoryBudget() >> 20);
}

vtkSplitVoxelVolumeMapper::~vtkSplitVoxelVolumeMapper()
{
  Internals& in = *this->Internal;
  if (vtkRenderWindowInteractor* interactor = in.TimerInteractor)
  {
    if (in.TimerId >= 0)
    {
      interactor->DestroyTimer(in.TimerId);
    }
    interactor->RemoveObserver(in.TimerObserver);
  }
}

void vtkSplitVoxelVolumeMapper::RequestNextFrame(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  vtkRenderWindow* window = ren->GetRenderWindow();
  vtkRenderWindowInteractor* interactor = window ? window->GetInteractor() : nullptr;
  if (!interactor || !interactor->GetInitialized() || in.TimerId >= 0)
  {
    return; // without an interactor, whoever renders renders again
  }
  if (interactor != in.TimerInteractor)
  {
    if (vtkRenderWindowInteractor* old = in.TimerInteractor)
    {
      old->RemoveObserver(in.TimerObserver);
    }
    vtkNew<vtkCallbackCommand> callback;
    callback->SetClientData(this);
    callback->SetCallback(
      [](vtkObject* caller, unsigned long, void* client, void* data)
      {
        auto* self = static_cast<vtkSplitVoxelVolumeMapper*>(client);
        Internals& internal = *self->Internal;
        if (!data || *static_cast<int*>(data) != internal.TimerId)
        {
          return;
        }
        internal.TimerId = -1;
        static_cast<vtkRenderWindowInteractor*>(caller)->Render();
      });
    in.TimerObserver = interactor->AddObserver(vtkCommand::TimerEvent, callback);
    in.TimerInteractor = interactor;
  }
  // Bricks arrive every few milliseconds; the next frame, a frame interval later, draws a batch.
  in.TimerId = interactor->CreateOneShotTimer(static_cast<unsigned long>(svx::Renderer::FrameInterval.count()));
}

int vtkSplitVoxelVolumeMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

vtkSplitVoxelImageData* vtkSplitVoxelVolumeMapper::GetSplitVoxelInput()
{
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->GetInputAlgorithm()->Update();
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (auto* ready = vtkSplitVoxelImageData::SafeDownCast(input); ready && ready->HasSplitVoxels())
  {
    this->Internal->DrawsCells = false;
    return ready;
  }
  if (!input)
  {
    return nullptr;
  }
  Internals& in = *this->Internal;
  const bool baselines = this->ReconstructionMode != SPLIT;
  // Point data or cell data, as vtkVolumeMapper's scalar mode says (the default: the point
  // scalars, else the cell scalars); the array SelectScalarArray names (ParaView's coloured
  // array), else the active scalars.
  const int mode = this->ScalarMode;
  const bool cells = mode == VTK_SCALAR_MODE_USE_CELL_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA ||
    (mode == VTK_SCALAR_MODE_DEFAULT && !input->GetPointData()->GetScalars() && input->GetCellData()->GetScalars());
  const bool byName = (mode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA) &&
    this->ArrayAccessMode == VTK_GET_ARRAY_BY_NAME && this->ArrayName;
  const std::string array = byName ? this->ArrayName : "";
  const bool inputLevel = this->InputLevel && !baselines;
  const bool stale = !in.Converted || input->GetMTime() > in.ConvertedAt ||
    in.Converter->GetKind() != this->InputKind || (baselines && !in.Converted->HasBaselines()) ||
    (inputLevel && !in.Converter->GetKeepInputLevel()) || array != in.ConvertedArray || cells != in.ConvertedCells;
  if (stale)
  {
    vtkSmartPointer<vtkImageData> converted = input;
    if (cells)
    {
      // A value per cell: an image whose points are the cells' centres.
      vtkDataArray* values =
        array.empty() ? input->GetCellData()->GetScalars() : input->GetCellData()->GetArray(array.c_str());
      if (!values)
      {
        vtkErrorMacro(<< "no cell array " << (array.empty() ? std::string("of active scalars") : "'" + array + "'")
                      << " to render");
        return nullptr;
      }
      int dims[3];
      double origin[3], spacing[3];
      input->GetDimensions(dims);
      input->GetOrigin(origin);
      input->GetSpacing(spacing);
      converted = vtkSmartPointer<vtkImageData>::New();
      for (int a = 0; a < 3; ++a)
      {
        if (dims[a] > 1)
        {
          origin[a] += 0.5 * spacing[a];
          --dims[a];
        }
      }
      converted->SetDimensions(dims);
      converted->SetOrigin(origin);
      converted->SetSpacing(spacing);
      converted->SetDirectionMatrix(input->GetDirectionMatrix());
      converted->GetPointData()->SetScalars(values);
    }
    in.ConvertedCells = cells;
    if (array.empty() || cells)
    {
      in.Converter->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
    }
    else
    {
      in.Converter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.c_str());
    }
    in.ConvertedArray = array;
    in.Converter->SetInputData(converted);
    in.Converter->SetKind(this->InputKind);
    in.Converter->SetBaselines(baselines);
    in.Converter->SetKeepInputLevel(inputLevel);
    in.Converter->SetNumberOfThreads(this->NumberOfThreads);
    in.Converter->Update();
    in.Converted = vtkSmartPointer<vtkSplitVoxelImageData>::New();
    in.Converted->ShallowCopy(in.Converter->GetOutput());
    in.ConvertedAt = input->GetMTime();
  }
  in.DrawsCells = cells;
  return in.Converted->HasSplitVoxels() ? in.Converted.Get() : nullptr;
}

/// Everything a frame needs, from the VTK objects.
struct vtkSplitVoxelVolumeMapper::Frame
{
  svx::Camera camera;
  svx::RenderSettings settings;
  vtkSmartPointer<vtkMatrix4x4> toData; ///< world to the data's coordinates
};

void vtkSplitVoxelVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  int width = 0, height = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  if (width < 1 || height < 1)
  {
    return;
  }
  double tolerance = this->PixelTolerance;
  vtkRenderWindow* window = ren->GetRenderWindow();
  const bool interactive = window && window->GetDesiredUpdateRate() > this->InteractiveUpdateRate;
  if (interactive)
  {
    tolerance *= this->InteractiveToleranceFactor;
  }
  Frame frame;
  if (!this->PrepareFrame(ren, vol, width, height, tolerance, frame))
  {
    return;
  }
  // Progressive frames need an interactor to ask for the next one; without one (a script, a
  // batch screenshot) each frame is complete.
  vtkRenderWindowInteractor* interactor = window ? window->GetInteractor() : nullptr;
  frame.settings.waitForBricks = !this->ProgressiveRendering || !interactor || !interactor->GetInitialized();
  if (interactive)
  {
    frame.settings.imageThreshold = static_cast<float>(this->InteractiveImageSampleThreshold);
  }
  if (interactive && this->InteractiveConstantCells)
  {
    // The smooth field costs several times the constant cells with plane shading and sharp
    // planes: those while the user drags, the smooth field in the still frame after it.
    frame.settings.reconstruction.split = svx::SplitReconstruction::Constant;
    frame.settings.reconstruction.shading = svx::SplitShading::Planes;
    frame.settings.reconstruction.edgeWidth = 0.0f;
  }
  Internals& in = *this->Internal;
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);

  // Rays stop at the opaque geometry drawn before the volume: its depth, back to world distances.
  // As VTK's own ray casters do, the depth buffer is read only when the renderer drew something.
  const bool geometry = ren->GetNumberOfPropsRendered() > 0;
  double aspect[2];
  ren->GetAspect(aspect);
  vtkNew<vtkMatrix4x4> toWindow;
  toWindow->DeepCopy(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect[0] / aspect[1], -1, 1));
  if (geometry)
  {
    in.Depths.resize(pixels);
    in.RayLimits.resize(pixels);
    window->GetZbufferData(x0, y0, x0 + width - 1, y0 + height - 1, in.Depths.data());
    vtkNew<vtkMatrix4x4> fromWindow;
    vtkMatrix4x4::Invert(toWindow, fromWindow);
    vtkSMPTools::For(0, height,
      [&](vtkIdType yBegin, vtkIdType yEnd)
      {
        for (int y = static_cast<int>(yBegin); y < static_cast<int>(yEnd); ++y)
        {
          for (int x = 0; x < width; ++x)
          {
            const size_t p = static_cast<size_t>(y) * width + x;
            if (in.Depths[p] >= 1.0f)
            {
              in.RayLimits[p] = std::numeric_limits<float>::infinity();
              continue;
            }
            const glm::dvec3 ndc(
              (x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0, 2.0 * in.Depths[p] - 1.0);
            // The distance along the pixel's ray, in the data's coordinates.
            const glm::vec3 data(transformPoint(frame.toData, transformPoint(fromWindow, ndc)));
            const svx::Ray ray = frame.camera.pixelRay(x, y);
            in.RayLimits[p] = std::max(0.0f, glm::dot(data - ray.origin, ray.direction));
          }
        }
      });
  }
  svx::RenderedImage image;
  if (!this->CastRays(frame, geometry ? in.RayLimits.data() : nullptr, image))
  {
    return;
  }
  this->RecordFrame(image, tolerance);
  if (!image.complete)
  {
    this->RequestNextFrame(ren);
  }

  in.Pixels.resize(pixels * 4);
  vtkSMPTools::For(0, static_cast<vtkIdType>(pixels),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        for (int c = 0; c < 4; ++c)
        {
          in.Pixels[4 * p + c] = static_cast<unsigned char>(std::clamp(image.rgba[p][c] * 255.0f + 0.5f, 0.0f, 255.0f));
        }
      }
    });
  // The image is drawn at the volume's nearest depth, so that geometry in front hides it.
  double bounds[6];
  vol->GetBounds(bounds);
  double nearest = 1.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec3 world(bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)], bounds[4 + (corner >> 2)]);
    nearest = std::min(nearest, 0.5 * (transformPoint(toWindow, world).z + 1.0));
  }
  in.Display->SetPreMultipliedColors(1);
  int size[2] = { width, height };
  int origin[2] = { 0, 0 };
  in.Display->RenderTexture(
    vol, ren, size, size, size, origin, static_cast<float>(std::clamp(nearest, 1e-6, 1.0)), in.Pixels.data());
}

double* vtkSplitVoxelVolumeMapper::GetBounds()
{
  auto* data = vtkSplitVoxelImageData::SafeDownCast(this->GetDataSetInput());
  if (data && data->IsPiece())
  {
    data->GetPieceBounds(this->Bounds);
    return this->Bounds;
  }
  return this->Superclass::GetBounds();
}

bool vtkSplitVoxelVolumeMapper::RenderToImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* output)
{
  if (!ren || !vol || !output || width < 1 || height < 1)
  {
    vtkErrorMacro("RenderToImage needs a renderer, a volume, an output image and a size of at least 1 x 1");
    return false;
  }
  Frame frame;
  if (!this->PrepareFrame(ren, vol, width, height, this->PixelTolerance, frame))
  {
    return false;
  }
  svx::RenderedImage image;
  if (!this->CastRays(frame, nullptr, image))
  {
    return false;
  }
  this->RecordFrame(image, this->PixelTolerance);
  output->Initialize();
  output->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(image.rgba.size()));
  vtkNew<vtkFloatArray> hits;
  hits->SetName("HitValue");
  hits->SetNumberOfTuples(static_cast<vtkIdType>(image.rgba.size()));
  const svx::ValueCodec& codec = this->Internal->Source->info().codec;
  for (size_t p = 0; p < image.rgba.size(); ++p)
  {
    const glm::vec4& c = image.rgba[p];
    const float tuple[4] = { c.r, c.g, c.b, c.a };
    rgba->SetTypedTuple(static_cast<vtkIdType>(p), tuple);
    hits->SetValue(static_cast<vtkIdType>(p),
      image.hitDepth[p] >= 0.0f ? static_cast<float>(codec.decode(image.hitCode[p]))
                                : std::numeric_limits<float>::quiet_NaN());
  }
  output->GetPointData()->SetScalars(rgba);
  output->GetPointData()->AddArray(hits);
  return true;
}

bool vtkSplitVoxelVolumeMapper::CastRays(const Frame& frame, const float* rayLimits, svx::RenderedImage& image)
{
  try
  {
    Internals& in = *this->Internal;
    image = in.Renderer->render(frame.camera, in.Transfer->GetTable(), frame.settings, rayLimits);
    return true;
  }
  catch (const std::exception& e)
  {
    // A level the volume does not have, a store that cannot be read: said, not thrown into VTK.
    vtkErrorMacro("cannot render: " << e.what());
    return false;
  }
}

void vtkSplitVoxelVolumeMapper::RecordFrame(const svx::RenderedImage& image, double tolerance)
{
  this->LastCutBricks = static_cast<vtkIdType>(image.cutBricks);
  this->LastCutCells = static_cast<vtkIdType>(image.cutCells);
  this->LastBricksTouched = static_cast<vtkIdType>(image.bricksTouched);
  this->LastCutTime = image.cutMilliseconds;
  this->LastRenderTime = image.renderMilliseconds;
  this->LastPixelTolerance = image.coarsened ? image.pixelTolerance : tolerance;
  this->LastComplete = image.complete;
  this->LastBricksMissing = static_cast<vtkIdType>(image.bricksMissing);
  if (image.complete)
  {
    this->LastFramesUntilComplete = this->IncompleteFrames + 1;
  }
  this->IncompleteFrames = image.complete ? 0 : this->IncompleteFrames + 1;
  this->LastCoarsened = image.coarsened;
  this->BudgetBytes = static_cast<vtkIdType>(image.budgetBytes);
  this->ResidentBytesPeak = static_cast<vtkIdType>(image.residentBytesPeak);
  this->BricksLoaded = static_cast<vtkIdType>(image.bricksLoaded);
  this->BricksEvicted = static_cast<vtkIdType>(image.bricksEvicted);
  this->LastBytesUploaded = static_cast<vtkIdType>(image.bytesUploaded + image.tableBytesUploaded);
  Internals& in = *this->Internal;
  in.LastBackend = image.backend;
  if (std::getenv("SVX_LOG_FRAMES"))
  {
    // What each rank of a parallel server drew, in its log.
    vtkMultiProcessController* ranks = vtkMultiProcessController::GetGlobalController();
    int lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    if (vtkSplitVoxelImageData* data = this->GetSplitVoxelInput())
    {
      data->GetPiece(lo, hi);
    }
    std::fprintf(stderr,
      "splitvoxel frame: rank %d of %d, piece [%d %d %d]-[%d %d %d]: a cut of %lld bricks, %lld bricks loaded so far, "
      "%.1f MiB resident at most\n",
      ranks ? ranks->GetLocalProcessId() : 0, ranks ? ranks->GetNumberOfProcesses() : 1, lo[0], lo[1], lo[2], hi[0],
      hi[1], hi[2], static_cast<long long>(this->LastCutBricks), static_cast<long long>(this->BricksLoaded),
      static_cast<double>(this->ResidentBytesPeak) / (1 << 20));
  }
  if (image.coarsened && !in.WarnedCoarsened)
  {
    vtkWarningMacro("the cut at pixel tolerance "
      << tolerance << " does not fit the memory budget of " << this->MemoryBudget << " MiB: drawn at tolerance "
      << image.pixelTolerance << " (level " << image.forcedLevel << "); raise MemoryBudget for the full detail");
    in.WarnedCoarsened = true;
  }
}

bool vtkSplitVoxelVolumeMapper::PrepareFrame(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, double tolerance, Frame& frame)
{
  Internals& in = *this->Internal;
  vtkSplitVoxelImageData* data = this->GetSplitVoxelInput();
  if (!data)
  {
    vtkErrorMacro("no input to render (a vtkSplitVoxelImageData or a vtkImageData with scalars)");
    return false;
  }
  if (data->GetVolumeSource() != in.Source || this->Backend != in.RendererBackend)
  {
    in.Renderer.reset();
    in.Source = data->GetVolumeSource();
    try
    {
      in.Renderer =
        std::make_unique<svx::Renderer>(in.Source, svx::makeBackend(static_cast<svx::Backend>(this->Backend)));
    }
    catch (const std::exception& e)
    {
      in.Source = nullptr;
      vtkErrorMacro("cannot render: " << e.what());
      return false;
    }
    in.RendererBackend = this->Backend;
    in.SampledProperty = nullptr;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  if (property != in.SampledProperty || property->GetMTime() > in.SampledAt)
  {
    if (!in.Transfer->Sample(property, in.Source->info().codec))
    {
      return false;
    }
    in.SampledProperty = property;
    in.SampledAt = property->GetMTime();
  }
  // The camera in the data's coordinates where the volume's matrix is rigid (it moves and turns
  // the volume); else in the world's, each ray mapped into the data's (a scaled or sheared
  // volume), its distances the data's, as VTK's mappers measure the opacity's unit distance.
  vtkCamera* camera = ren->GetActiveCamera();
  frame.toData = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix4x4::Invert(vol->GetMatrix(), frame.toData);
  const bool rigid = isRigid(vol->GetMatrix());
  vtkMatrix4x4* toCamera = rigid ? frame.toData.Get() : nullptr;
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  const glm::dvec3 p = transformPoint(toCamera, glm::dvec3(position[0], position[1], position[2]));
  const glm::dvec3 f = transformPoint(toCamera, glm::dvec3(focal[0], focal[1], focal[2]));
  const glm::dvec3 u = transformPoint(toCamera, glm::dvec3(up[0], up[1], up[2]), 0.0);
  frame.camera =
    svx::lookAt(glm::vec3(p), glm::vec3(f), glm::vec3(u), static_cast<float>(camera->GetViewAngle()), width, height);
  if (!rigid)
  {
    frame.camera.mapsRays = true;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        frame.camera.toData[c][r] = static_cast<float>(frame.toData->GetElement(r, c)); // glm: column major
      }
      frame.camera.toDataOffset[r] = static_cast<float>(frame.toData->GetElement(r, 3));
    }
  }
  frame.camera.parallel = camera->GetParallelProjection() != 0;
  frame.camera.parallelScale = static_cast<float>(camera->GetParallelScale());
  // Rays start at the near clipping plane and end at the far one, as VTK's mappers' do.
  double clippingRange[2];
  camera->GetClippingRange(clippingRange);
  frame.camera.clipNear = static_cast<float>(clippingRange[0]);
  frame.camera.clipFar = static_cast<float>(clippingRange[1]);
  const svx::ValueCodec& codec = in.Source->info().codec;
  switch (this->BlendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      frame.settings.blend = svx::BlendMode::Composite;
      break;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      frame.settings.blend = svx::BlendMode::Maximum;
      break;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      frame.settings.blend = svx::BlendMode::Minimum;
      break;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
    {
      frame.settings.blend = svx::BlendMode::Average;
      // The values the average takes (AverageIPScalarRange), as codes.
      if (codec.kind() == svx::VolumeKind::Intensity)
      {
        const double* range = this->GetAverageIPScalarRange();
        frame.settings.blending.averageLow = codec.encode(std::max(range[0], -1e300));
        frame.settings.blending.averageHigh = codec.encode(std::min(range[1], 1e300));
      }
      break;
    }
    case vtkVolumeMapper::ADDITIVE_BLEND:
      frame.settings.blend = svx::BlendMode::Additive;
      break;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
    {
      // The property's isovalues, as (fractional) codes, ascending.
      frame.settings.blend = svx::BlendMode::Isosurface;
      vtkContourValues* values = property->GetIsoSurfaceValues();
      const int count = values ? values->GetNumberOfContours() : 0;
      if (codec.kind() != svx::VolumeKind::Intensity)
      {
        vtkErrorMacro("the isosurface blend mode draws intensities, not labels");
        return false;
      }
      if (count > svx::MaxIsoValues)
      {
        vtkErrorMacro("the isosurface blend mode takes at most " << svx::MaxIsoValues << " isovalues, not " << count);
        return false;
      }
      svx::BlendParameters& blending = frame.settings.blending;
      blending.isoCount = count;
      for (int i = 0; i < count; ++i)
      {
        blending.isoValues[i] = static_cast<float>((values->GetValue(i) - codec.offset()) / codec.scale());
      }
      std::sort(blending.isoValues, blending.isoValues + count);
      break;
    }
    default:
    {
      static const char* const names[] = { "composite", "maximum intensity", "minimum intensity",
        "average intensity", "additive", "isosurface", "slice" };
      const bool named = this->BlendMode >= 0 && this->BlendMode < 7;
      vtkErrorMacro("the " << (named ? names[this->BlendMode] : "unknown") << " blend mode (" << this->BlendMode
                           << ") is not drawn by this mapper; composite, maximum, minimum and average "
                              "intensity, additive and isosurface are");
      return false;
    }
  }
  // Clipping planes (in the world) and cropping (in the data's coordinates), as VTK's mappers.
  if (vtkPlaneCollection* planes = this->GetClippingPlanes())
  {
    if (planes->GetNumberOfItems() > svx::MaxClipPlanes)
    {
      vtkErrorMacro("" << planes->GetNumberOfItems() << " clipping planes: this mapper takes at most "
                       << svx::MaxClipPlanes);
      return false;
    }
    for (int i = 0; i < planes->GetNumberOfItems(); ++i)
    {
      frame.settings.clip.planes[frame.settings.clip.planeCount++] =
        planeInData(planes->GetItem(i), vol->GetMatrix(), frame.toData);
    }
  }
  // A parallel reader's piece: the planes between it and the other ranks' pieces, half-way
  // between the voxels on either side (each rank draws its own voxels, and nothing twice).
  if (data->IsPiece())
  {
    int lo[3], hi[3];
    data->GetPiece(lo, hi);
    const svx::VolumeInfo& v = in.Source->info();
    const bool empty = hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2];
    if (empty && frame.settings.clip.planeCount < svx::MaxClipPlanes)
    {
      // More ranks than bricks: this one's piece is empty, and a plane that keeps nothing draws it.
      frame.settings.clip.planes[frame.settings.clip.planeCount++] = glm::vec4(0.0f, 0.0f, 0.0f, -1.0f);
    }
    for (int a = 0; a < 3 && !empty; ++a)
    {
      for (const bool upper : { false, true })
      {
        const int at = upper ? hi[a] : lo[a];
        if (at <= 0 || at >= v.dims[a])
        {
          continue; // the volume's own face
        }
        if (frame.settings.clip.planeCount == svx::MaxClipPlanes)
        {
          vtkErrorMacro("a piece's faces and the clipping planes: this mapper takes at most " << svx::MaxClipPlanes
                                                                                          << " planes");
          return false;
        }
        glm::vec4 plane(0.0f);
        const double face = v.origin[a] + (at - 0.5) * v.spacing[a];
        plane[a] = upper ? -1.0f : 1.0f;
        plane.w = static_cast<float>(upper ? face : -face);
        frame.settings.clip.planes[frame.settings.clip.planeCount++] = plane;
      }
    }
  }
  if (this->Cropping)
  {
    const double* c = this->CroppingRegionPlanes;
    frame.settings.clip.cropping = true;
    frame.settings.clip.cropLo = glm::vec3(glm::dvec3(c[0], c[2], c[4]));
    frame.settings.clip.cropHi = glm::vec3(glm::dvec3(c[1], c[3], c[5]));
    frame.settings.clip.cropRegions = static_cast<uint32_t>(this->CroppingRegionFlags) & svx::AllCropRegions;
  }
  frame.settings.mode = static_cast<svx::RenderMode>(this->ReconstructionMode);
  frame.settings.cut.pixelTolerance = static_cast<float>(tolerance);
  frame.settings.cut.forcedLevel = this->Level;
  frame.settings.cut.inputLevel = this->InputLevel;
  // VTK's bounds: the outermost voxels' centres; for cell data, the outermost cells' faces.
  frame.settings.centreBounds = !this->Internal->DrawsCells;
  frame.settings.shading = vtkSplitVoxelTransferFunction::GetShading(property);
  frame.settings.shading.fullShadingGradient = this->FullShadingGradient < 0.0
    ? -1.0f
    : static_cast<float>(in.Source->info().codec.toCodeUnits(this->FullShadingGradient));
  setLights(ren, frame.camera, frame.toData, frame.settings.shading);
  frame.settings.reconstruction.split = static_cast<svx::SplitReconstruction>(this->SplitReconstruction);
  frame.settings.reconstruction.shading = static_cast<svx::SplitShading>(this->SplitShading);
  frame.settings.reconstruction.edgeWidth = static_cast<float>(this->EdgeWidth);
  frame.settings.reconstruction.samplesPerCell = static_cast<float>(this->SamplesPerCell);
  frame.settings.imageStep = this->ImageSampleDistance;
  frame.settings.imageThreshold = static_cast<float>(this->ImageSampleThreshold);
  frame.settings.task.threads = this->NumberOfThreads;
  frame.settings.memoryBudget = static_cast<size_t>(this->MemoryBudget) << 20;
  frame.settings.deviceMemoryBudget = static_cast<size_t>(this->DeviceMemoryBudget) << 20;
  if (frame.settings.memoryBudget != in.BudgetAt)
  {
    in.WarnedCoarsened = false;
    in.BudgetAt = frame.settings.memoryBudget;
  }
  return true;
}

const char* vtkSplitVoxelVolumeMapper::GetLastBackend() const
{
  return this->Internal->LastBackend.c_str();
}

void vtkSplitVoxelVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->Display->ReleaseGraphicsResources(window);
}

void vtkSplitVoxelVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PixelTolerance: " << this->PixelTolerance << "\n";
  os << indent << "InputLevel: " << this->InputLevel << "\n";
  os << indent << "ReconstructionMode: " << this->ReconstructionMode << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "SplitReconstruction: " << this->SplitReconstruction << "\n";
  os << indent << "SplitShading: " << this->SplitShading << "\n";
  os << indent << "EdgeWidth: " << this->EdgeWidth << "\n";
  os << indent << "SamplesPerCell: " << this->SamplesPerCell << "\n";
  os << indent << "FullShadingGradient: " << this->FullShadingGradient << "\n";
  os << indent << "InputKind: " << this->InputKind << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "InteractiveToleranceFactor: " << this->InteractiveToleranceFactor << "\n";
  os << indent << "InteractiveConstantCells: " << this->InteractiveConstantCells << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "ImageSampleThreshold: " << this->ImageSampleThreshold << "\n";
  os << indent << "InteractiveImageSampleThreshold: " << this->InteractiveImageSampleThreshold << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << " MiB\n";
  os << indent << "Backend: " << svx::backendName(static_cast<svx::Backend>(this->Backend)) << "\n";
  os << indent << "DeviceMemoryBudget: " << this->DeviceMemoryBudget << " MiB\n";
  os << indent << "ProgressiveRendering: " << this->ProgressiveRendering << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
