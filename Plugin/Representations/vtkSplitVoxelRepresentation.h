/**
 * @class vtkSplitVoxelRepresentation
 * @brief ParaView's "Split Voxel" representation: image data drawn by vtkSplitVoxelVolumeMapper
 * in the render view.
 *
 * For a split-voxel dataset (the reader's, the converter's) and for plain image data, which the
 * mapper converts on first use and keeps until the data changes (SetInputKind: labels or
 * intensities). Colour and opacity come from ParaView's lookup table and scalar opacity
 * function for the coloured array, through the vtkVolumeProperty that vtkVolumeRepresentation
 * shares with the actor: editing them redraws without converting again. The mapper coarsens
 * its cut while the user interacts (the render window's desired update rate) and refines it in
 * the still render that follows.
 *
 * The data stays where it is (the data server, or the builtin session); the client draws the
 * outline of the bounds only when it holds no data.
 */
#ifndef vtkSplitVoxelRepresentation_h
#define vtkSplitVoxelRepresentation_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkSplitVoxelRepresentationsModule.h"
#include "vtkVolumeRepresentation.h"

class vtkImageData;
class vtkPolyDataMapper;
class vtkSplitVoxelVolumeMapper;

class VTKSPLITVOXELREPRESENTATIONS_EXPORT vtkSplitVoxelRepresentation : public vtkVolumeRepresentation
{
public:
  /// Creates the representation: unshaded, and on pvbatch and the servers without progressive
  /// frames (each frame whole, as a screenshot needs).
  static vtkSplitVoxelRepresentation* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelRepresentation, vtkVolumeRepresentation);
  /// Prints vtkVolumeRepresentation's state and the mapper.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The render view's requests: on update, keeps the volume on the ranks that hold it and
  /// sends the outline of its bounds everywhere, with ordered compositing by those bounds; on
  /// render, gives the mapper this rank's data (the levels included) and the coloured array.
  int ProcessViewRequest(
    vtkInformationRequestKey* requestType, vtkInformation* inInfo, vtkInformation* outInfo) override;

  ///@{
  /// Lighting, on the volume property.
  void SetShade(bool shade);
  void SetAmbient(double value);
  void SetDiffuse(double value);
  void SetSpecular(double value);
  void SetSpecularPower(double value);
  ///@}

  ///@{
  /// Passed on to vtkSplitVoxelVolumeMapper.
  void SetPixelTolerance(double pixels);
  void SetReconstructionMode(int mode);
  void SetInputKind(int kind);
  /// The mapper's MemoryBudget, in MiB; 0 or less: the mapper's default (a quarter of the
  /// machine's memory, at most 4096).
  void SetMemoryBudget(int mebibytes);
  /// vtkVolumeMapper's blend mode (composite, maximum, minimum or average intensity, additive,
  /// isosurface).
  void SetMapperBlendMode(int mode);
  /// vtkVolumeMapper's cropping: on or off, the region planes (xmin, xmax, ymin, ymax, zmin,
  /// zmax in the data's coordinates) and which of the 27 regions are kept (its flags).
  void SetMapperCropping(int on);
  void SetMapperCroppingRegionPlanes(double xmin, double xmax, double ymin, double ymax, double zmin, double zmax);
  void SetMapperCroppingRegionFlags(int flags);
  ///@}

  /// The mapper (tests, and what its properties do not reach).
  vtkSplitVoxelVolumeMapper* GetMapper() { return this->Mapper; }

protected:
  vtkSplitVoxelRepresentation();
  ~vtkSplitVoxelRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

private:
  vtkSplitVoxelRepresentation(const vtkSplitVoxelRepresentation&) = delete;
  void operator=(const vtkSplitVoxelRepresentation&) = delete;

  /// The coloured array, on the mapper; the actor hidden while there is none.
  void UpdateColorArray();

  vtkSmartPointer<vtkImageData> Cache; ///< this rank's data (none on a client)
  vtkNew<vtkSplitVoxelVolumeMapper> Mapper;
  vtkNew<vtkPolyDataMapper> OutlineMapper;
  int DefaultMemoryBudget = 0;
};

#endif
