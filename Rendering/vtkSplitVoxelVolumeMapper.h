/**
 * @class vtkSplitVoxelVolumeMapper
 * @brief A volume mapper for split-voxel octrees: a CUDA ray caster, and the CPU reference.
 *
 * Its input is a vtkSplitVoxelImageData (from vtkSplitVoxelConverter or vtkSplitVoxelReader),
 * or a plain vtkImageData, which it converts once (InputKind says labels or intensities) and
 * keeps until the input changes. Colour and opacity come from the vtkVolumeProperty like VTK's
 * own mappers: the colour transfer function, the scalar opacity per
 * ScalarOpacityUnitDistance (as extinction), shading on or off with ambient, diffuse, specular
 * and specular power; label volumes are sampled at their exact label values.
 *
 * PixelTolerance picks the octree cut: a brick is refined while its cells project larger than
 * that many pixels. It bounds the work in image space too: rays are cast on a grid every
 * ImageSampleDistance pixels (by default the largest power of two within the tolerance) and,
 * between four of them, only where they differ by more than ImageSampleThreshold; elsewhere the
 * pixels are blended. While the user interacts (the render window asks for more than
 * InteractiveUpdateRate frames per second) the tolerance is multiplied by
 * InteractiveToleranceFactor and the threshold is InteractiveImageSampleThreshold; the still
 * frame that follows refines both again.
 *
 * The octree's bricks live in a cache of MemoryBudget MiB, filled from the store by background
 * threads while rays run. With ProgressiveRendering (the default) and an interactor, a frame
 * never waits for the disk: a brick not loaded yet is drawn from its finest loaded ancestor,
 * and the mapper asks the interactor for another frame until the cut is complete. Without an
 * interactor (scripts, batch screenshots) every frame waits for its complete cut. A cut that
 * does not fit the budget is drawn coarser, with one warning.
 *
 * Backend says where rays are cast: AUTO (the default) on a CUDA device where the build has
 * CUDA and a device is present, else on the CPU threads; CPU; or CUDA, an error where there is
 * none. Both run the same per-ray code and draw the same picture; the CUDA device keeps the
 * bricks the frames use in a pool of DeviceMemoryBudget MiB, uploading each once.
 *
 * The image goes through VTK's ray-cast image display helper: rays stop at the depth of the
 * opaque geometry already drawn, and the image is drawn at the volume's nearest depth, so that
 * geometry occludes the volume and is occluded by it. RenderToImage renders without OpenGL.
 */
#ifndef vtkSplitVoxelVolumeMapper_h
#define vtkSplitVoxelVolumeMapper_h

#include "vtkSplitVoxelRenderingModule.h"
#include "vtkVolumeMapper.h"

#include <memory>

class vtkImageData;
class vtkSplitVoxelImageData;
namespace svx
{
struct RenderedImage;
}

class VTKSPLITVOXELRENDERING_EXPORT vtkSplitVoxelVolumeMapper : public vtkVolumeMapper
{
public:
  /// Creates a mapper with the defaults below (a memory budget of a quarter of the machine's
  /// memory, at most 4096 MiB).
  static vtkSplitVoxelVolumeMapper* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelVolumeMapper, vtkVolumeMapper);
  /// Prints vtkVolumeMapper's settings, then each setting below.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Refine the octree while a cell projects larger than this many pixels, 1e-3 to 1e6.
  /// Default 1.
  vtkSetClampMacro(PixelTolerance, double, 1e-3, 1e6);
  vtkGetMacro(PixelTolerance, double);
  ///@}

  ///@{
  /// Intensities, split voxels: below the split levels, draw the input's own voxels (trilinear,
  /// as VTK's mappers do) where the finest split cells project larger than PixelTolerance. A
  /// plain vtkImageData input keeps them from its conversion (2 bytes a voxel); a store has
  /// them when it was converted with baselines. Default on, on the CPU and CUDA paths.
  vtkSetMacro(InputLevel, bool);
  vtkGetMacro(InputLevel, bool);
  vtkBooleanMacro(InputLevel, bool);
  ///@}

  /// What is drawn: the split voxels or a pyramid (SetReconstructionMode).
  enum ReconstructionModes
  {
    SPLIT = 0,
    NEAREST = 1,
    LINEAR = 2
  };

  ///@{
  /// Split voxels (the default), or the nearest or trilinear pyramid for comparison (a store
  /// needs Baselines for them; a plain vtkImageData input is converted again with them).
  vtkSetClampMacro(ReconstructionMode, int, SPLIT, LINEAR);
  vtkGetMacro(ReconstructionMode, int);
  void SetReconstructionModeToSplit() { this->SetReconstructionMode(SPLIT); }
  void SetReconstructionModeToNearest() { this->SetReconstructionMode(NEAREST); }
  void SetReconstructionModeToLinear() { this->SetReconstructionMode(LINEAR); }
  ///@}

  /// How values vary inside split-voxel cells (SetSplitReconstruction).
  enum SplitReconstructions
  {
    CONSTANT = 0,
    SMOOTH = 1
  };

  ///@{
  /// Split mode, intensities: values blended between neighbouring cells but never across a
  /// plane (SMOOTH, the default), or each cell constant as in the paper (CONSTANT). Labels are
  /// always constant.
  vtkSetClampMacro(SplitReconstruction, int, CONSTANT, SMOOTH);
  vtkGetMacro(SplitReconstruction, int);
  void SetSplitReconstructionToConstant() { this->SetSplitReconstruction(CONSTANT); }
  void SetSplitReconstructionToSmooth() { this->SetSplitReconstruction(SMOOTH); }
  ///@}

  /// How split-voxel cells are shaded (SetSplitShading).
  enum SplitShadings
  {
    PAPER_SHADING = 0,
    PLANE_SHADING = 1,
    GRADIENT_SHADING = 2
  };

  ///@{
  /// Split mode: GRADIENT_SHADING (the default) shades intensities with the gradient of the
  /// cells' mean values (labels as PLANE_SHADING); PLANE_SHADING shades split cells with their
  /// plane and uniform cells with the plane of a boundary next to them; PAPER_SHADING leaves
  /// uniform cells unshaded, as the paper does.
  vtkSetClampMacro(SplitShading, int, PAPER_SHADING, GRADIENT_SHADING);
  vtkGetMacro(SplitShading, int);
  void SetSplitShadingToPaper() { this->SetSplitShading(PAPER_SHADING); }
  void SetSplitShadingToPlanes() { this->SetSplitShading(PLANE_SHADING); }
  void SetSplitShadingToGradient() { this->SetSplitShading(GRADIENT_SHADING); }
  ///@}

  ///@{
  /// Split mode, intensities: split cells join their two values by a ramp this many input
  /// voxels wide across their plane, as a scan shows a sharp boundary. 0: a sharp step (the
  /// paper). Default 3.
  vtkSetClampMacro(EdgeWidth, double, 0.0, 64.0);
  vtkGetMacro(EdgeWidth, double);
  ///@}

  ///@{
  /// Samples per cell edge where values vary inside a cell (trilinear mode, smooth uniform
  /// cells, edges). Default 2 (half a cell apart).
  vtkSetClampMacro(SamplesPerCell, double, 0.25, 64.0);
  vtkGetMacro(SamplesPerCell, double);
  ///@}

  ///@{
  /// The gradient, in data units per input voxel, from which a sample is fully shaded; weaker
  /// gradients blend towards the unshaded colour, so homogeneous regions stay unshaded. 0 (the
  /// default): full shading wherever there is a gradient, as VTK's mappers shade; negative: 1/16
  /// of the data range for intensities, 0 for labels (svx render's default).
  vtkSetMacro(FullShadingGradient, double);
  vtkGetMacro(FullShadingGradient, double);
  ///@}

  ///@{
  /// Render this level everywhere instead of choosing by tolerance; -1 (the default) chooses.
  /// A level the volume does not have is an error at the next render, which draws nothing.
  vtkSetClampMacro(Level, int, -1, 30);
  vtkGetMacro(Level, int);
  ///@}

  /// What a plain vtkImageData input holds (SetInputKind).
  enum InputKinds
  {
    LABELS = 0,
    INTENSITY = 1
  };

  ///@{
  /// What a plain vtkImageData input holds, for converting it. Default INTENSITY.
  vtkSetClampMacro(InputKind, int, LABELS, INTENSITY);
  vtkGetMacro(InputKind, int);
  void SetInputKindToLabels() { this->SetInputKind(LABELS); }
  void SetInputKindToIntensity() { this->SetInputKind(INTENSITY); }
  ///@}

  ///@{
  /// Image-space level of detail: pixels between the rays of the first grid (0, the default:
  /// the largest power of two within the pixel tolerance, at most 16; 1: a ray per pixel), and
  /// the difference of premultiplied colour (0 to 1) between neighbouring rays above which the
  /// pixels between them get their own rays (default 0.25; 0.5 while interacting).
  vtkSetClampMacro(ImageSampleDistance, int, 0, 16);
  vtkGetMacro(ImageSampleDistance, int);
  vtkSetClampMacro(ImageSampleThreshold, double, 0.0, 1.0);
  vtkGetMacro(ImageSampleThreshold, double);
  vtkSetClampMacro(InteractiveImageSampleThreshold, double, 0.0, 1.0);
  vtkGetMacro(InteractiveImageSampleThreshold, double);
  ///@}

  ///@{
  /// Interaction: above this desired update rate of the render window (frames per second,
  /// default 1) the tolerance is multiplied by the factor (1 to 1e6, default 4).
  vtkSetClampMacro(InteractiveUpdateRate, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InteractiveUpdateRate, double);
  vtkSetClampMacro(InteractiveToleranceFactor, double, 1.0, 1e6);
  vtkGetMacro(InteractiveToleranceFactor, double);
  /// While interacting, draw split levels with constant cells, plane shading and sharp planes
  /// (several times faster than the smooth field); the still frame after it is smooth again.
  /// Default on.
  vtkSetMacro(InteractiveConstantCells, bool);
  vtkGetMacro(InteractiveConstantCells, bool);
  vtkBooleanMacro(InteractiveConstantCells, bool);
  ///@}

  ///@{
  /// MiB the brick cache may hold; the default is a quarter of the machine's memory, at most
  /// 4096. A cut that does not fit is coarsened (a larger tolerance, or a coarser Level) until
  /// it does, and the mapper warns once.
  vtkSetClampMacro(MemoryBudget, int, 1, VTK_INT_MAX);
  vtkGetMacro(MemoryBudget, int);
  ///@}

  ///@{
  /// Where rays are cast (see the class description). A CUDA backend asked for where the build
  /// or the machine has none is an error at the next render, which draws nothing.
  enum Backends
  {
    AUTO_BACKEND = 0,
    CPU_BACKEND = 1,
    CUDA_BACKEND = 2
  };
  vtkSetClampMacro(Backend, int, AUTO_BACKEND, CUDA_BACKEND);
  vtkGetMacro(Backend, int);
  void SetBackendToAuto() { this->SetBackend(AUTO_BACKEND); }
  void SetBackendToCPU() { this->SetBackend(CPU_BACKEND); }
  void SetBackendToCUDA() { this->SetBackend(CUDA_BACKEND); }
  /// The backend the last frame ran on: "cpu" or "cuda" ("" before the first frame).
  const char* GetLastBackend() const;
  ///@}

  ///@{
  /// MiB the CUDA device's brick pool may hold; 0 (the default): half the device's free
  /// memory. The cut fits both this and MemoryBudget.
  vtkSetClampMacro(DeviceMemoryBudget, int, 0, VTK_INT_MAX);
  vtkGetMacro(DeviceMemoryBudget, int);
  /// Bytes the last frame sent to the device: bricks (with the visibility a new transfer
  /// function changed), and the tables that changed (cut, index, transfer function).
  vtkGetMacro(LastBytesUploaded, vtkIdType);
  ///@}

  ///@{
  /// On (the default), where the render window has an initialized interactor: Render() draws
  /// what the cache holds, ancestors for the bricks still loading, and asks the interactor for
  /// another frame until the cut is complete. Off, or without an interactor: each frame waits
  /// for every brick of its cut. RenderToImage always waits.
  vtkSetMacro(ProgressiveRendering, bool);
  vtkGetMacro(ProgressiveRendering, bool);
  vtkBooleanMacro(ProgressiveRendering, bool);
  ///@}

  ///@{
  /// The brick cache after the last frame: whether the frame drew its complete cut, how many of
  /// its bricks came from an ancestor, how many frames the last complete cut took (1: at once),
  /// whether the budget coarsened the cut; the budget, the most the cache has held, and the
  /// bricks it has loaded and evicted. With the environment variable SVX_LOG_FRAMES set, each
  /// frame also writes them to stderr, a line naming the rank (of a parallel server) and its piece.
  vtkGetMacro(LastComplete, bool);
  vtkGetMacro(LastBricksMissing, vtkIdType);
  vtkGetMacro(LastFramesUntilComplete, int);
  vtkGetMacro(LastCoarsened, bool);
  vtkGetMacro(BudgetBytes, vtkIdType);
  vtkGetMacro(ResidentBytesPeak, vtkIdType);
  vtkGetMacro(BricksLoaded, vtkIdType);
  vtkGetMacro(BricksEvicted, vtkIdType);
  ///@}

  ///@{
  /// Worker threads; 0 (the default) uses every core.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The last frame: bricks in its cut, cells they hold, bricks its rays entered, and the
  /// milliseconds of the cut and of the rays.
  vtkGetMacro(LastCutBricks, vtkIdType);
  vtkGetMacro(LastCutCells, vtkIdType);
  vtkGetMacro(LastBricksTouched, vtkIdType);
  vtkGetMacro(LastCutTime, double);
  vtkGetMacro(LastRenderTime, double);
  /// The tolerance the last frame used (larger while interacting).
  vtkGetMacro(LastPixelTolerance, double);
  ///@}

  /// Draws the volume into `ren`'s viewport (vtkVolumeMapper's entry point, which the
  /// renderer calls): converts a plain input if needed, casts the rays of the cut for the
  /// camera, stopping at the depth of the geometry already drawn, and draws the image at the
  /// volume's nearest depth. Errors (no input, an unsupported blend mode) draw nothing.
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  ///@{
  /// The input's bounds; for a store's piece under a parallel server, what the mapper draws of
  /// it (vtkSplitVoxelImageData::GetPieceBounds), so that the compositing keeps all of it.
  double* GetBounds() override;
  using vtkVolumeMapper::GetBounds;
  ///@}

  /// Renders the volume as `ren`'s active camera sees it into `output` (width x height pixels,
  /// point arrays "RGBA": float, premultiplied, and "HitValue": the data value where each ray's
  /// opacity reached 0.5, NaN where it never did), without OpenGL. Returns false on error.
  bool RenderToImage(vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* output);

  /// Releases the OpenGL texture of the image display helper for `window`; the brick cache and
  /// the CUDA device's pool stay.
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// The split-voxel volume being rendered (the input, or its conversion, made now if the
  /// input changed); updates the input first. Null without an input, or when its conversion
  /// failed (the error says why).
  vtkSplitVoxelImageData* GetSplitVoxelInput();

protected:
  vtkSplitVoxelVolumeMapper();
  ~vtkSplitVoxelVolumeMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  double PixelTolerance = 1.0;
  bool InputLevel = true;
  int ReconstructionMode = SPLIT;
  int Level = -1;
  int SplitReconstruction; ///< these four from svx::Reconstruction's defaults
  int SplitShading;
  double EdgeWidth;
  double SamplesPerCell;
  double FullShadingGradient = 0.0;
  bool InteractiveConstantCells = true;
  int InputKind = INTENSITY;
  double InteractiveUpdateRate = 1.0;
  double InteractiveToleranceFactor = 4.0;
  int ImageSampleDistance = 0;
  double ImageSampleThreshold; ///< these two from svx::RenderSettings' defaults
  double InteractiveImageSampleThreshold;
  int NumberOfThreads = 0;
  vtkIdType LastCutBricks = 0;
  vtkIdType LastCutCells = 0;
  vtkIdType LastBricksTouched = 0;
  double LastCutTime = 0.0;
  double LastRenderTime = 0.0;
  double LastPixelTolerance = 1.0;
  int MemoryBudget;
  int Backend = AUTO_BACKEND;
  int DeviceMemoryBudget = 0;
  vtkIdType LastBytesUploaded = 0;
  bool ProgressiveRendering = true;
  bool LastComplete = true;
  vtkIdType LastBricksMissing = 0;
  int LastFramesUntilComplete = 1;
  int IncompleteFrames = 0;
  bool LastCoarsened = false;
  vtkIdType BudgetBytes = 0;
  vtkIdType ResidentBytesPeak = 0;
  vtkIdType BricksLoaded = 0;
  vtkIdType BricksEvicted = 0;

private:
  vtkSplitVoxelVolumeMapper(const vtkSplitVoxelVolumeMapper&) = delete;
  void operator=(const vtkSplitVoxelVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;

  struct Frame;
  /// The camera, settings and transfer function of a frame of width x height pixels.
  bool PrepareFrame(vtkRenderer* ren, vtkVolume* vol, int width, int height, double tolerance, Frame& frame);
  /// Casts the frame's rays; false, with a VTK error, when the renderer throws.
  bool CastRays(const Frame& frame, const float* rayLimits, svx::RenderedImage& image);
  /// Copies the counters and timings of the frame just rendered.
  void RecordFrame(const svx::RenderedImage& image, double tolerance);
  /// While bricks load: another frame from the interactor, once they may have arrived.
  void RequestNextFrame(vtkRenderer* ren);
};

#endif
