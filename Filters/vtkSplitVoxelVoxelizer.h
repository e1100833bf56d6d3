/**
 * @class vtkSplitVoxelVoxelizer
 * @brief Turns surface meshes into a label volume through OpenVDB, a slab at a time.
 *
 * Each connection of the input port is a vtkPolyData (its polygons triangulated) and gets the
 * label of its place: the first connection 1, the next 2, and so on, unless SetInputLabel gives
 * another; voxels outside every mesh are 0, and where meshes overlap the later connection wins.
 * SetInputTransform moves a mesh (placing statues in a scene) before it is voxelized.
 *
 * The grid covers the meshes' bounds and Padding voxels around: VoxelSize world units per
 * voxel, or, when VoxelSize is 0 (the default), Resolution voxels along the longest side of the
 * bounds. The output's "Labels" array is unsigned char while the labels are at most 255, else
 * unsigned short.
 *
 * Each mesh becomes a sparse OpenVDB mask once (memory grows with the surfaces); only the
 * requested update extent is labelled, so vtkSplitVoxelConverter streams a scene far too large
 * to exist densely into a store slab by slab. A closed mesh is classified exactly by its signed
 * distance. A mesh with holes (scans) is closed morphologically: holes narrower than twice
 * ClosingRadius voxels are sealed; one whose holes are wider keeps only its surface, with a
 * warning. A radius above 12 voxels is closed on a coarser grid, the surface kept at full
 * resolution, so that memory keeps growing with the surface. svx::vdb::MeshVoxelizer
 * (Module/svx/vdb) does the work.
 *
 * @sa vtkSplitVoxelConverter
 */
#ifndef vtkSplitVoxelVoxelizer_h
#define vtkSplitVoxelVoxelizer_h

#include "vtkImageAlgorithm.h"
#include "vtkSplitVoxelFiltersModule.h"

#include <memory>

class vtkAbstractTransform;
namespace svx
{
class SurfacePlanes;
}

class VTKSPLITVOXELFILTERS_EXPORT vtkSplitVoxelVoxelizer : public vtkImageAlgorithm
{
public:
  /// Creates a voxelizer of 256 voxels along the longest side, 2 voxels of padding.
  static vtkSplitVoxelVoxelizer* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelVoxelizer, vtkImageAlgorithm);
  /// Prints VoxelSize, Resolution, Padding and ClosingRadius.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// World units per voxel; 0 (the default): the bounds' longest side over Resolution. Meshes
  /// whose bounds are a point need one (the update fails otherwise), and so does a grid that
  /// would pass 2^30 voxels along an axis.
  vtkSetClampMacro(VoxelSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /// Voxels along the longest side of the meshes' bounds when VoxelSize is 0. Default 256.
  vtkSetClampMacro(Resolution, int, 1, 1 << 20);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// Empty voxels around the bounds on every side. Default 2.
  vtkSetClampMacro(Padding, int, 0, 1 << 16);
  vtkGetMacro(Padding, int);
  ///@}

  ///@{
  /// Voxels: meshes with holes narrower than twice this are sealed. Default 4.
  vtkSetClampMacro(ClosingRadius, int, 1, 256);
  vtkGetMacro(ClosingRadius, int);
  ///@}

  ///@{
  /// Moves the mesh of input connection `connection` (nullptr: as it is, the default). The
  /// transform's changes count as the voxelizer's (GetMTime). A negative connection is an
  /// error and changes nothing.
  void SetInputTransform(int connection, vtkAbstractTransform* transform);
  vtkAbstractTransform* GetInputTransform(int connection);
  ///@}

  ///@{
  /// The label of input connection `connection`, 1 to 65535 (0: connection + 1, the default).
  /// Connections may share a label: a mesh too large for one level set (OpenVDB's costs memory
  /// by the surface's area) voxelizes in pieces, each alone. A negative connection or a label
  /// out of range is an error and changes nothing.
  void SetInputLabel(int connection, int label);
  int GetInputLabel(int connection);
  ///@}

  ///@{
  /// After an update: per mesh (input connection), whether it was closed, sealed, or could only
  /// keep its surface, and how many voxels it holds before overlaps; false and 0 before, or for
  /// a mesh that does not exist.
  bool GetMeshClosed(int mesh);
  bool GetMeshSealed(int mesh);
  bool GetMeshSurfaceOnly(int mesh);
  vtkIdType GetMeshVoxels(int mesh);
  /// Bytes the meshes' masks take (0 before an update).
  vtkIdType GetMaskMemory();
  ///@}

  /// After an update: writes the labels as an OpenVDB file (an Int32 grid "labels", constant
  /// regions as tiles), the sparse form VFX tools read. False, with an error, on failure.
  bool WriteVDB(const char* path);

#if !defined(__VTK_WRAP__)
  /// The meshes' planes for the split voxels of these labels (svx::vdb::MeshSurfacePlanes), for
  /// vtkSplitVoxelConverter::SetSurfacePlanes; voxelizes the meshes first if that is still to
  /// do. Null, with the update's error, when they cannot be voxelized.
  std::shared_ptr<const svx::SurfacePlanes> MakeSurfacePlanes();
#endif

  /// The latest of the voxelizer's own modification time and its input transforms'.
  vtkMTimeType GetMTime() override;

protected:
  vtkSplitVoxelVoxelizer();
  ~vtkSplitVoxelVoxelizer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double VoxelSize = 0.0;
  int Resolution = 256;
  int Padding = 2;
  int ClosingRadius = 4;

private:
  vtkSplitVoxelVoxelizer(const vtkSplitVoxelVoxelizer&) = delete;
  void operator=(const vtkSplitVoxelVoxelizer&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
