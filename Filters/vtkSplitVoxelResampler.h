/**
 * @class vtkSplitVoxelResampler
 * @brief Samples a level of a split-voxel volume back into image scalars (sharp values).
 *
 * The output grid has SamplingRate samples per input voxel along each axis: rate 1 gives the
 * input grid itself, with each voxel taking the sharp split-voxel value at its centre, so the
 * result can be compared voxel for voxel with the input; higher rates show the planes inside
 * each split voxel. Scalars have the input volume's type and array name. Only the requested
 * update extent is sampled, so a downstream vtkExtractVOI makes a close-up at a high rate cheap.
 *
 * @sa vtkSplitVoxelConverter
 */
#ifndef vtkSplitVoxelResampler_h
#define vtkSplitVoxelResampler_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelResampler : public vtkImageAlgorithm
{
public:
  static vtkSplitVoxelResampler* New();
  vtkTypeMacro(vtkSplitVoxelResampler, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Samples per input voxel along each axis (1 to 16). Default 1.
  vtkSetClampMacro(SamplingRate, int, 1, 16);
  vtkGetMacro(SamplingRate, int);
  ///@}

  ///@{
  /// Which level to sample, 0 being the finest. Default 0.
  vtkSetClampMacro(Level, int, 0, 64);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// Worker threads; 0 (the default) uses every core.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkSplitVoxelResampler() = default;
  ~vtkSplitVoxelResampler() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SamplingRate = 1;
  int Level = 0;
  int NumberOfThreads = 0;

private:
  vtkSplitVoxelResampler(const vtkSplitVoxelResampler&) = delete;
  void operator=(const vtkSplitVoxelResampler&) = delete;
};

#endif
