#include "vtkSplitVoxelVoxelizer.h"

#include "svx/vdb/MeshSurfacePlanes.h"
#include "svx/vdb/MeshVoxelizer.h"

#include "vtkAbstractTransform.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkSplitVoxelVoxelizer);

struct vtkSplitVoxelVoxelizer::Internals
{
  std::map<int, vtkSmartPointer<vtkAbstractTransform>> Transforms;
  std::map<int, int> Labels;
  size_t MeshCount = 0;
  int LargestLabel = 0;
  svx::vdb::VoxelGrid Grid;
  std::shared_ptr<const svx::vdb::MeshVoxelizer> Voxelizer;
  vtkMTimeType MeshesAt = 0;    ///< when MeshCount and Grid were taken
  vtkMTimeType VoxelizedAt = 0; ///< when Voxelizer was made
};

vtkSplitVoxelVoxelizer::vtkSplitVoxelVoxelizer()
  : Internal(std::make_unique<Internals>())
{
}

vtkSplitVoxelVoxelizer::~vtkSplitVoxelVoxelizer() = default;

void vtkSplitVoxelVoxelizer::SetInputTransform(int connection, vtkAbstractTransform* transform)
{
  if (connection < 0)
  {
    vtkErrorMacro("SetInputTransform: no connection " << connection);
    return;
  }
  this->Internal->Transforms[connection] = transform;
  this->Modified();
}

vtkAbstractTransform* vtkSplitVoxelVoxelizer::GetInputTransform(int connection)
{
  const auto it = this->Internal->Transforms.find(connection);
  return it == this->Internal->Transforms.end() ? nullptr : it->second.Get();
}

void vtkSplitVoxelVoxelizer::SetInputLabel(int connection, int label)
{
  if (connection < 0 || label < 0 || label > 65535)
  {
    vtkErrorMacro("SetInputLabel: connection " << connection << " cannot have label " << label
                                               << " (labels are 1 to 65535; 0 for the connection's place + 1)");
    return;
  }
  if (label == 0)
  {
    this->Internal->Labels.erase(connection);
  }
  else
  {
    this->Internal->Labels[connection] = label;
  }
  this->Modified();
}

int vtkSplitVoxelVoxelizer::GetInputLabel(int connection)
{
  const auto it = this->Internal->Labels.find(connection);
  return it == this->Internal->Labels.end() ? connection + 1 : it->second;
}

vtkMTimeType vtkSplitVoxelVoxelizer::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& entry : this->Internal->Transforms)
  {
    if (entry.second)
    {
      t = std::max(t, entry.second->GetMTime());
    }
  }
  return t;
}

int vtkSplitVoxelVoxelizer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

namespace
{
/// The labels' array: bytes while they fit.
vtkSmartPointer<vtkDataArray> labelArrayFor(int largestLabel)
{
  if (largestLabel <= 255)
  {
    return vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  return vtkSmartPointer<vtkUnsignedShortArray>::New();
}

/// A mesh's triangles (polygons and strips triangulated), its points moved by `transform`.
/// A mesh of triangles alone is read as it is, without a triangulated copy.
svx::vdb::TriangleMesh trianglesOf(vtkPolyData* input, vtkAbstractTransform* transform)
{
  vtkSmartPointer<vtkPolyData> triangles = input;
  if (input->GetNumberOfStrips() > 0 || input->GetPolys()->IsHomogeneous() != 3)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    triangles = triangulate->GetOutput();
  }
  svx::vdb::TriangleMesh mesh;
  mesh.points.reserve(static_cast<size_t>(triangles->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < triangles->GetNumberOfPoints(); ++i)
  {
    double p[3];
    triangles->GetPoint(i, p);
    if (transform)
    {
      transform->TransformPoint(p, p);
    }
    mesh.points.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
  vtkCellArray* polys = triangles->GetPolys();
  mesh.triangles.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    if (n == 3)
    {
      mesh.triangles.emplace_back(static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]));
    }
  }
  return mesh;
}

/// Grows [lo, hi] by a mesh's points, moved by `transform`.
void addBounds(vtkPolyData* input, vtkAbstractTransform* transform, double lo[3], double hi[3])
{
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (transform)
    {
      transform->TransformPoint(p, p);
    }
    for (int a = 0; a < 3; ++a)
    {
      // As the voxelizer will see it: in floats.
      const double v = static_cast<float>(p[a]);
      lo[a] = std::min(lo[a], v);
      hi[a] = std::max(hi[a], v);
    }
  }
}
} // namespace

int vtkSplitVoxelVoxelizer::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  const int connections = inputVector[0]->GetNumberOfInformationObjects();
  if (connections < 1)
  {
    vtkErrorMacro("no mesh to voxelize: connect at least one vtkPolyData");
    return 0;
  }
  // The grid depends on the meshes' bounds: bring them up to date now.
  vtkMTimeType inputsAt = this->GetMTime();
  for (int c = 0; c < connections; ++c)
  {
    this->GetInputAlgorithm(0, c)->Update(this->GetInputConnection(0, c)->GetIndex());
    if (vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], c))
    {
      inputsAt = std::max(inputsAt, mesh->GetMTime());
    }
  }
  if (!in.Voxelizer || inputsAt > in.MeshesAt)
  {
    in.Voxelizer.reset();
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (int c = 0; c < connections; ++c)
    {
      vtkPolyData* input = vtkPolyData::GetData(inputVector[0], c);
      if (!input || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
      {
        vtkErrorMacro("mesh " << c + 1 << " has no polygons to voxelize");
        return 0;
      }
      addBounds(input, this->GetInputTransform(c), lo, hi);
    }
    in.MeshCount = static_cast<size_t>(connections);
    in.LargestLabel = 0;
    for (int c = 0; c < connections; ++c)
    {
      in.LargestLabel = std::max(in.LargestLabel, this->GetInputLabel(c));
    }
    const double longest = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
    const double size = this->VoxelSize > 0.0 ? this->VoxelSize : longest / this->Resolution;
    if (!(size > 0.0) || !std::isfinite(size))
    {
      vtkErrorMacro("the meshes are flat points: set VoxelSize");
      return 0;
    }
    svx::vdb::VoxelGrid grid;
    grid.voxelSize = size;
    for (int a = 0; a < 3; ++a)
    {
      const double cells = std::ceil((hi[a] - lo[a]) / size) + 1.0 + 2.0 * this->Padding;
      if (cells > std::numeric_limits<int>::max() / 2)
      {
        vtkErrorMacro("a grid of " << cells << " voxels along an axis is too large: raise VoxelSize");
        return 0;
      }
      grid.dims[a] = static_cast<int>(cells);
      grid.origin[a] = lo[a] - this->Padding * size;
    }
    in.Grid = grid;
    in.MeshesAt = inputsAt;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, in.Grid.dims.x - 1, 0, in.Grid.dims.y - 1, 0, in.Grid.dims.z - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), in.Grid.origin.x, in.Grid.origin.y, in.Grid.origin.z);
  outInfo->Set(vtkDataObject::SPACING(), in.Grid.voxelSize, in.Grid.voxelSize, in.Grid.voxelSize);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, in.LargestLabel <= 255 ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT, 1);
  return 1;
}

int vtkSplitVoxelVoxelizer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every mesh, whole, whatever slab is asked for.
  for (int c = 0; c < inputVector[0]->GetNumberOfInformationObjects(); ++c)
  {
    vtkInformation* info = inputVector[0]->GetInformationObject(c);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

int vtkSplitVoxelVoxelizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  try
  {
    if (!in.Voxelizer || in.VoxelizedAt < in.MeshesAt || in.VoxelizedAt < this->GetMTime())
    {
      svx::vdb::VoxelizeOptions options;
      options.closingRadius = this->ClosingRadius;
      if (!in.Labels.empty())
      {
        for (size_t c = 0; c < in.MeshCount; ++c)
        {
          options.labels.push_back(static_cast<uint16_t>(this->GetInputLabel(static_cast<int>(c))));
        }
      }
      this->UpdateProgress(0.0);
      // One mesh's triangles at a time, read from the inputs (which the pipeline keeps).
      const auto meshAt = [&](size_t c)
      {
        svx::vdb::TriangleMesh mesh =
          trianglesOf(vtkPolyData::GetData(inputVector[0], static_cast<int>(c)), this->GetInputTransform(int(c)));
        if (mesh.triangles.empty())
        {
          throw std::invalid_argument("mesh " + std::to_string(c + 1) + " has no triangles to voxelize");
        }
        return mesh;
      };
      in.Voxelizer = std::make_shared<const svx::vdb::MeshVoxelizer>(in.MeshCount, meshAt, in.Grid, options);
      in.VoxelizedAt = std::max(in.MeshesAt, this->GetMTime());
      for (size_t m = 0; m < in.Voxelizer->reports().size(); ++m)
      {
        if (in.Voxelizer->reports()[m].surfaceOnly)
        {
          vtkWarningMacro("mesh " << m + 1 << " has holes wider than " << 2 * this->ClosingRadius
                                  << " voxels: only its surface is labelled (close the mesh, or raise ClosingRadius)");
        }
      }
    }
    int extent[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
    output->SetExtent(extent);
    output->SetOrigin(in.Grid.origin.x, in.Grid.origin.y, in.Grid.origin.z);
    output->SetSpacing(in.Grid.voxelSize, in.Grid.voxelSize, in.Grid.voxelSize);
    // Bytes for labels up to 255, else shorts: half the slab the converter holds, usually.
    const vtkSmartPointer<vtkDataArray> labels = labelArrayFor(in.LargestLabel);
    labels->SetName("Labels");
    const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1, nz = extent[5] - extent[4] + 1;
    labels->SetNumberOfTuples(nx * ny * nz);
    const size_t sx = static_cast<size_t>(in.Grid.dims.x), sy = static_cast<size_t>(in.Grid.dims.y);
    std::vector<uint16_t> slice(sx * sy);
    const auto fill = [&](auto* to)
    {
      for (int z = extent[4]; z <= extent[5]; ++z)
      {
        in.Voxelizer->labelSlab(z, z + 1, slice.data());
        for (int y = extent[2]; y <= extent[3]; ++y)
        {
          std::copy(slice.begin() + static_cast<std::ptrdiff_t>(y * sx + extent[0]),
            slice.begin() + static_cast<std::ptrdiff_t>(y * sx + extent[1] + 1),
            to + ((z - extent[4]) * ny + (y - extent[2])) * nx);
        }
      }
    };
    if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(labels))
    {
      fill(bytes->GetPointer(0));
    }
    else
    {
      fill(vtkUnsignedShortArray::SafeDownCast(labels)->GetPointer(0));
    }
    output->GetPointData()->SetScalars(labels);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot voxelize: " << e.what());
    return 0;
  }
  return 1;
}

namespace
{
/// The report of a mesh after an update, or an empty one.
svx::vdb::MeshReport reportOf(const std::shared_ptr<const svx::vdb::MeshVoxelizer>& voxelizer, int mesh)
{
  return voxelizer && mesh >= 0 && mesh < static_cast<int>(voxelizer->reports().size())
    ? voxelizer->reports()[static_cast<size_t>(mesh)]
    : svx::vdb::MeshReport{};
}
} // namespace

bool vtkSplitVoxelVoxelizer::GetMeshClosed(int mesh)
{
  return reportOf(this->Internal->Voxelizer, mesh).closed;
}

bool vtkSplitVoxelVoxelizer::GetMeshSealed(int mesh)
{
  return reportOf(this->Internal->Voxelizer, mesh).sealed;
}

bool vtkSplitVoxelVoxelizer::GetMeshSurfaceOnly(int mesh)
{
  return reportOf(this->Internal->Voxelizer, mesh).surfaceOnly;
}

vtkIdType vtkSplitVoxelVoxelizer::GetMeshVoxels(int mesh)
{
  return static_cast<vtkIdType>(reportOf(this->Internal->Voxelizer, mesh).voxels);
}

std::shared_ptr<const svx::SurfacePlanes> vtkSplitVoxelVoxelizer::MakeSurfacePlanes()
{
  if (!this->Internal->Voxelizer)
  {
    // The meshes voxelized (one voxel asked for: the masks are made whole).
    const int one[6] = { 0, 0, 0, 0, 0, 0 };
    if (!this->UpdateExtent(one) || !this->Internal->Voxelizer)
    {
      return nullptr; // the update said why
    }
  }
  std::vector<svx::vdb::TriangleMesh> meshes;
  for (int c = 0; c < this->GetNumberOfInputConnections(0); ++c)
  {
    meshes.push_back(
      trianglesOf(vtkPolyData::SafeDownCast(this->GetInputDataObject(0, c)), this->GetInputTransform(c)));
  }
  return std::make_shared<svx::vdb::MeshSurfacePlanes>(this->Internal->Voxelizer, meshes);
}

bool vtkSplitVoxelVoxelizer::WriteVDB(const char* path)
{
  if (!this->Internal->Voxelizer || !path)
  {
    vtkErrorMacro("WriteVDB: nothing voxelized yet (update first), or no path");
    return false;
  }
  try
  {
    this->Internal->Voxelizer->writeVdb(path);
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
}

vtkIdType vtkSplitVoxelVoxelizer::GetMaskMemory()
{
  return this->Internal->Voxelizer ? static_cast<vtkIdType>(this->Internal->Voxelizer->memoryBytes()) : 0;
}

void vtkSplitVoxelVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "ClosingRadius: " << this->ClosingRadius << "\n";
}
