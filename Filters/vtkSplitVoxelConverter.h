/**
 * @class vtkSplitVoxelConverter
 * @brief Converts a vtkImageData into a split-voxel octree, in memory or streamed into a store.
 *
 * The input's active point scalars (or the array chosen with SetInputArrayToProcess) must be a
 * single component of an 8-, 16- or 32-bit integer or floating-point type. Kind says whether
 * they are labels (a segmentation) or intensities (a scan). The output is a
 * vtkSplitVoxelImageData with the input's geometry and every level of the octree (DESIGN
 * section 2), up to the level whose grid fits one brick; with Baselines, also the nearest and
 * trilinear pyramids.
 *
 * The input is read in slabs of its z extent through VTK's streaming (one UPDATE_EXTENT per
 * slab), so with a reader that reads sub-extents (vtkImageReader for raw files, vtkNrrdReader,
 * vtkNIFTIImageReader, vtkXMLImageDataReader) peak memory is bounded by a slab rather than by
 * the volume. vtkMetaImageReader (VTK 9.2) corrupts memory when asked for a sub-extent, so it
 * is asked for the whole volume instead; read uncompressed MetaImage through vtkImageReader to
 * stream it (`svx convert` does). With a FileName the octree goes to a
 * store on disk, row by row in transactions: a conversion killed at any moment resumes when
 * run again with the same settings and input (InputDescription tells inputs apart); a file
 * that is not a split-voxel store is never overwritten. Work is multi-threaded and reports
 * progress through VTK's progress events; AbortExecute stops it.
 *
 * @sa vtkSplitVoxelResampler, vtkSplitVoxelImageData, vtkSplitVoxelReader
 */
#ifndef vtkSplitVoxelConverter_h
#define vtkSplitVoxelConverter_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <memory>
#include <string>
#include <vector>

class vtkSplitVoxelImageData;
namespace svx
{
class SurfacePlanes;
}

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelConverter : public vtkImageAlgorithm
{
public:
  /// Creates a converter with the fit's defaults (svx::FitParameters), bricks of 32 cells.
  static vtkSplitVoxelConverter* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelConverter, vtkImageAlgorithm);
  /// Prints every setting below (the fit's, the brick size, the store, the threads).
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What the input's values are (SetKind).
  enum KindType
  {
    LABELS = 0,
    INTENSITY = 1
  };

  ///@{
  /// Labels (a segmentation, values are ids) or intensities (a scan). Default: INTENSITY.
  vtkSetClampMacro(Kind, int, LABELS, INTENSITY);
  vtkGetMacro(Kind, int);
  void SetKindToLabels() { this->SetKind(LABELS); }
  void SetKindToIntensity() { this->SetKind(INTENSITY); }
  ///@}

  ///@{
  /// N: input voxels per split-voxel edge at the finest level, a power of two. Default 2.
  /// Clamped to 1 to 64; a value that is not a power of two fails the next update with an
  /// error.
  vtkSetClampMacro(BlockSize, int, 1, 64);
  vtkGetMacro(BlockSize, int);
  ///@}

  ///@{
  /// M: layers of neighbouring cells added around each block for the fit, 0 to 8. Default 1.
  vtkSetClampMacro(Overlap, int, 0, 8);
  vtkGetMacro(Overlap, int);
  ///@}

  /// Which voxels a split voxel's fit takes its statistics from (SetFitStatistics).
  enum FitStatisticsTypes
  {
    WINDOW = 0,
    BLOCK = 1
  };

  ///@{
  /// Which voxels choose each split voxel's values and plane: the block's own (BLOCK, the
  /// default, which keeps thin structures), or the whole window of block and overlap (WINDOW,
  /// the paper's). With BLOCK the overlap only lends uniform blocks the plane of a boundary
  /// next to them, for shading.
  vtkSetClampMacro(FitStatistics, int, WINDOW, BLOCK);
  vtkGetMacro(FitStatistics, int);
  void SetFitStatisticsToWindow() { this->SetFitStatistics(WINDOW); }
  void SetFitStatisticsToBlock() { this->SetFitStatistics(BLOCK); }
  ///@}

  /// What the coarser levels of labels are fitted to (SetCoarseFit).
  enum CoarseFitTypes
  {
    HIERARCHY = 0,
    DIRECT = 1
  };

  ///@{
  /// What the levels above the first are fitted to, for labels: the input's label statistics
  /// under each cell (DIRECT, the default, which keeps thin structures), or the split voxels of
  /// the level below (HIERARCHY, the paper's). Intensities always use the hierarchy.
  vtkSetClampMacro(CoarseFit, int, HIERARCHY, DIRECT);
  vtkGetMacro(CoarseFit, int);
  void SetCoarseFitToHierarchy() { this->SetCoarseFit(HIERARCHY); }
  void SetCoarseFitToDirect() { this->SetCoarseFit(DIRECT); }
  ///@}

  /// The value an intensity cluster keeps of its voxels (SetIntensityValue).
  enum IntensityValueTypes
  {
    MEDIAN = 0,
    MEAN = 1
  };

  ///@{
  /// Intensities: the value each cluster of a split voxel, and each uniform voxel, keeps of its
  /// voxels: their mean (MEAN, the default: the least squared error, sharper pictures at coarse
  /// levels) or their lower median (MEDIAN, the paper's).
  vtkSetClampMacro(IntensityValue, int, MEDIAN, MEAN);
  vtkGetMacro(IntensityValue, int);
  void SetIntensityValueToMedian() { this->SetIntensityValue(MEDIAN); }
  void SetIntensityValueToMean() { this->SetIntensityValue(MEAN); }
  ///@}

  /// Where a split voxel's plane crosses its cell (SetPlanePlacement).
  enum PlanePlacementTypes
  {
    BARYCENTRES = 0,
    VOLUME = 1
  };

  ///@{
  /// Where a split voxel's plane crosses its cell: where each side holds its class's share of the
  /// cell's voxels (VOLUME, the default: thin structures stay thin at coarse levels), or between
  /// the classes' barycentres, divided by their counts (BARYCENTRES, the paper's).
  vtkSetClampMacro(PlanePlacement, int, BARYCENTRES, VOLUME);
  vtkGetMacro(PlanePlacement, int);
  void SetPlanePlacementToBarycentres() { this->SetPlanePlacement(BARYCENTRES); }
  void SetPlanePlacementToVolume() { this->SetPlanePlacement(VOLUME); }
  ///@}

  ///@{
  /// Classes whose barycentres are closer than this many cells give a uniform split voxel.
  /// Default 0.25.
  vtkSetClampMacro(SeparationThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SeparationThreshold, double);
  ///@}

  ///@{
  /// Intensities: 2-means clusters whose means differ by less than this (in data units) give a
  /// uniform split voxel. Default 20.
  vtkSetClampMacro(IntensityThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(IntensityThreshold, double);
  ///@}

  ///@{
  /// Intensities: the cap on 2-means iterations. Default 16.
  vtkSetClampMacro(MaxIterations, int, 1, 1000);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /// Cells per brick edge (the unit of storage and of the octree), 2 to 256. Default 32.
  vtkSetClampMacro(BrickSize, int, 2, 256);
  vtkGetMacro(BrickSize, int);
  ///@}

  ///@{
  /// Also build the nearest and trilinear pyramids (level 0 = the input). Default off.
  vtkSetMacro(Baselines, bool);
  vtkGetMacro(Baselines, bool);
  vtkBooleanMacro(Baselines, bool);
  ///@}

  ///@{
  /// An octree kept in memory (no FileName), of intensities, without Baselines: also keep the
  /// input level (level 0 of the trilinear pyramid, 2 bytes a voxel), which
  /// vtkSplitVoxelVolumeMapper draws beneath the split levels where their cells project larger
  /// than its pixel tolerance. A store keeps it with Baselines. Default off.
  vtkSetMacro(KeepInputLevel, bool);
  vtkGetMacro(KeepInputLevel, bool);
  vtkBooleanMacro(KeepInputLevel, bool);
  ///@}

  ///@{
  /// The store to write (an SQLite file); empty (the default) keeps the octree in memory.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// What the input is (a file name, size and time, say): a store is only resumed from the
  /// input it was started from. Default empty.
  vtkSetStdStringFromCharMacro(InputDescription);
  vtkGetCharFromStdStringMacro(InputDescription);
  ///@}

  ///@{
  /// Worker threads; 0 (the default) uses every core.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// How the last update went: "converted", "resumed" (a store an earlier run left unfinished)
  /// or "up to date" (a complete store of the same settings and input was already there).
  const char* GetLastOutcome() const { return this->LastOutcome.c_str(); }

  /// The output: the split-voxel volume of the last update; empty (no split voxels) before
  /// the first, after a conversion that failed or was aborted, and for a piece converted alone,
  /// which shows nothing until the pieces are merged.
  vtkSplitVoxelImageData* GetOutput();

#if !defined(__VTK_WRAP__)
  /// Labels made from surfaces: split voxels take their planes from them (svx/fit/
  /// SurfacePlanes.h) where they give one. Null, the default: the fit's planes. Part of what a
  /// store is made with: give InputDescription a word for it, so that a resume does not mix.
  void SetSurfacePlanes(std::shared_ptr<const svx::SurfacePlanes> planes);
#endif

  ///@{
  /// Labels: the values the volume holds, when they are known (0 to the number of classes of a
  /// segmentation, say). The conversion then skips its scan of the input for them, which a
  /// piece converted alone (svx convert --piece) makes over the whole input; a value of the
  /// input not among them is an error. None (the default): the scan finds them.
  void SetLabelValues(const std::vector<double>& values);
  const std::vector<double>& GetLabelValues() const { return this->LabelValues; }
  ///@}

  /// Makes the output a vtkSplitVoxelImageData (REQUEST_DATA_OBJECT, which the executive
  /// could not do by name); every other request goes to vtkImageAlgorithm.
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSplitVoxelConverter();
  ~vtkSplitVoxelConverter() override;

  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The fit parameters start at svx::FitParameters' defaults.
  int Kind = INTENSITY;
  int BlockSize;
  int Overlap;
  double SeparationThreshold;
  double IntensityThreshold;
  int MaxIterations;
  int FitStatistics;
  int CoarseFit;
  int IntensityValue;
  int PlanePlacement;
  int BrickSize;
  bool Baselines = false;
  bool KeepInputLevel = false;
  std::string FileName;
  std::string InputDescription;
  int NumberOfThreads = 0;

private:
  vtkSplitVoxelConverter(const vtkSplitVoxelConverter&) = delete;
  void operator=(const vtkSplitVoxelConverter&) = delete;

  struct Run;
  void StartRun(vtkInformation* inInfo, int piece, int pieces);
  void StartRun(vtkInformation* inInfo, Run& run);
  void ProcessSlab(vtkImageData* input, vtkDataArray* scalars);
  /// The scan is done (with ranks: every rank's): the codec, then the build.
  void FinishScan();
  /// Phase 1 is done: the coarser levels; in pieces, with ranks, the merge on rank 0.
  void FinishBuild();
  void StartBuild();
  void Finish(vtkSplitVoxelImageData* output);

  std::unique_ptr<Run> Current;
  std::string LastOutcome;
  std::shared_ptr<const svx::SurfacePlanes> SurfacePlanes;
  std::vector<double> LabelValues;
};

#endif
