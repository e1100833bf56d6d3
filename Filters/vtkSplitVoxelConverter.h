/**
 * @class vtkSplitVoxelConverter
 * @brief Converts a vtkImageData into split voxels (one level: one split voxel per N^3 block).
 *
 * The input's active point scalars (or the array chosen with SetInputArrayToProcess) must be a
 * single component of an 8-, 16- or 32-bit integer or floating-point type. Kind says whether
 * they are labels (a segmentation) or intensities (a scan). The output is a
 * vtkSplitVoxelImageData with the input's geometry. The work is multi-threaded and reports
 * progress through VTK's progress events; AbortExecute stops it.
 *
 * @sa vtkSplitVoxelResampler, vtkSplitVoxelImageData
 */
#ifndef vtkSplitVoxelConverter_h
#define vtkSplitVoxelConverter_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

class vtkSplitVoxelImageData;

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelConverter : public vtkImageAlgorithm
{
public:
  static vtkSplitVoxelConverter* New();
  vtkTypeMacro(vtkSplitVoxelConverter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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
  /// N: input voxels per split-voxel edge. Default 2.
  vtkSetClampMacro(BlockSize, int, 1, 64);
  vtkGetMacro(BlockSize, int);
  ///@}

  ///@{
  /// M: layers of neighbouring voxels added around each block for the fit. Default 2.
  vtkSetClampMacro(Overlap, int, 0, 8);
  vtkGetMacro(Overlap, int);
  ///@}

  ///@{
  /// Classes whose barycentres are closer than this many input voxels give a uniform split
  /// voxel. Default 0.25.
  vtkSetClampMacro(SeparationThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SeparationThreshold, double);
  ///@}

  ///@{
  /// Intensities: 2-means clusters whose means differ by less than this (in data units) give a
  /// uniform split voxel. Default 10.
  vtkSetClampMacro(IntensityThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(IntensityThreshold, double);
  ///@}

  ///@{
  /// Intensities: the cap on 2-means iterations. Default 16.
  vtkSetClampMacro(MaxIterations, int, 1, 1000);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /// Worker threads; 0 (the default) uses every core.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  vtkSplitVoxelImageData* GetOutput();

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSplitVoxelConverter();
  ~vtkSplitVoxelConverter() override = default;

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
  int NumberOfThreads = 0;

private:
  vtkSplitVoxelConverter(const vtkSplitVoxelConverter&) = delete;
  void operator=(const vtkSplitVoxelConverter&) = delete;
};

#endif
