/**
 * @class vtkSplitVoxelResampler
 * @brief Samples a level of a split-voxel volume back into image scalars.
 *
 * Any level L of the octree (cells of 2^L input voxels) can be sampled, in any of its
 * representations: split voxels (sharp values), or, when the converter built them, the
 * nearest pyramid (each cell's value) and the trilinear pyramid (interpolated between cell
 * centres). The output grid has SamplingRate samples per input voxel along each axis: rate 1
 * gives the input grid itself, whatever the level, so the result can be compared voxel for
 * voxel with the input and sliced like it; higher rates show the planes inside split voxels.
 * Scalars have the input volume's type and array name. Only the requested update extent is
 * sampled, so a downstream vtkExtractVOI makes a close-up at a high rate cheap.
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
  /// Creates a resampler of the finest split level at rate 1.
  static vtkSplitVoxelResampler* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelResampler, vtkImageAlgorithm);
  /// Prints SamplingRate, Level, Representation and NumberOfThreads.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Samples per input voxel along each axis (1 to 16). Default 1.
  vtkSetClampMacro(SamplingRate, int, 1, 16);
  vtkGetMacro(SamplingRate, int);
  ///@}

  ///@{
  /// Which level to sample: L has cells of 2^L input voxels. -1 (the default) is the finest
  /// level of the chosen representation. A level the volume does not have is an error at the
  /// next update, which names the levels there are.
  vtkSetClampMacro(Level, int, -1, 30);
  vtkGetMacro(Level, int);
  ///@}

  /// Which of the octree's representations to sample (SetRepresentation).
  enum RepresentationType
  {
    SPLIT = 0,
    NEAREST = 1,
    LINEAR = 2
  };

  ///@{
  /// Split voxels (the default), or the nearest or trilinear pyramid (built only when the
  /// converter had Baselines on; otherwise the update fails with an error saying so).
  vtkSetClampMacro(Representation, int, SPLIT, LINEAR);
  vtkGetMacro(Representation, int);
  void SetRepresentationToSplit() { this->SetRepresentation(SPLIT); }
  void SetRepresentationToNearest() { this->SetRepresentation(NEAREST); }
  void SetRepresentationToLinear() { this->SetRepresentation(LINEAR); }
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
  int Level = -1;
  int Representation = SPLIT;
  int NumberOfThreads = 0;

private:
  vtkSplitVoxelResampler(const vtkSplitVoxelResampler&) = delete;
  void operator=(const vtkSplitVoxelResampler&) = delete;
};

#endif
