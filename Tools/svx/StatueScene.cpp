#include "StatueScene.h"

#include "Commands.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTransform.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace svxtool
{

namespace
{
constexpr double FloorThickness = 1.0 / 32.0; // the scene is 1 unit wide
constexpr int GridCells = 4;
constexpr double Footprint = 0.85; // of a cell's width, at most

vtkSmartPointer<vtkPolyData> readMesh(const std::filesystem::path& path)
{
  if (!std::filesystem::is_regular_file(path))
  {
    throw CommandError{ path.string() + " is missing: give the folder of the meshes with --meshes (../shared/data)" };
  }
  const auto reading = [&](auto reader)
  {
    reader->SetFileName(path.c_str());
    return vtkSmartPointer<vtkAlgorithm>(reader);
  };
  const std::string ext = path.extension().string();
  const vtkSmartPointer<vtkAlgorithm> reader = ext == ".obj" ? reading(vtkSmartPointer<vtkOBJReader>::New())
    : ext == ".ply"                                          ? reading(vtkSmartPointer<vtkPLYReader>::New())
                                                             : reading(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPolys() == 0)
  {
    throw CommandError{ "cannot read a mesh from " + path.string() };
  }
  // Held while the scene converts: lucy's 28 M triangles take half as much in 32-bit ids.
  mesh->GetPolys()->ConvertTo32BitStorage();
  mesh->GetPointData()->Initialize(); // normals, colours: not used
  return mesh;
}
} // namespace

const std::vector<StatueMesh>& statueMeshes()
{
  static const std::vector<StatueMesh> meshes = {
    { "mesh_stanford_happy_buddha/buddha.obj", "happy buddha", 'y', 1.0 },
    { "mesh_stanford_lucy/lucy.ply", "lucy", 'z', 1.0 },
    { "mesh_ggg_scanned_objects/Angel_decimated.vtp", "angel", 'z', 0.8 },
    { "mesh_stanford_armadillo/armadillo.obj", "armadillo", 'y', 0.6 },
    { "mesh_nefertiti/nefertiti.obj", "nefertiti", 'z', 0.6 },
    { "mesh_stanford_dragon/dragon.obj", "dragon", 'y', 0.5 },
    { "mesh_cyberware_horse/horse.ply", "horse", 'z', 0.5 },
    { "mesh_ggg_scanned_objects/blackVase_decimated.vtp", "black vase", 'z', 0.55 },
    { "mesh_ggg_scanned_objects/seaVase_decimated.vtp", "sea vase", 'z', 0.5 },
    { "mesh_ggg_scanned_objects/plasticVase_decimated.vtp", "plastic vase", 'z', 0.45 },
    { "mesh_ggg_scanned_objects/owl_decimated.vtp", "owl", 'z', 0.4 },
    { "mesh_stanford_bunny/bunny.ply", "bunny", 'y', 0.35 },
    { "mesh_ggg_scanned_objects/birdBath_decimated.vtp", "bird bath", 'z', 0.3 },
  };
  return meshes;
}

vtkSmartPointer<vtkSplitVoxelVoxelizer> statueScene(const std::string& meshes, int size, int closingRadius)
{
  auto scene = vtkSmartPointer<vtkSplitVoxelVoxelizer>::New();
  // The floor: welded boxes (closed, so classified exactly), FloorTiles x FloorTiles of them
  // sharing label 1: OpenVDB's level set of a surface costs memory by its area, and one box
  // would take 1.9 GB at 2048 voxels wide. Their borders lie between voxel centres, so that each
  // voxel is in one box.
  const double voxel = 1.0 / std::max(size - 1, 1);
  const auto border = [&](int k) {
    return k == 0 ? 0.0 : k == FloorTiles ? 1.0 : (std::round(k * (size - 1.0) / FloorTiles) + 0.5) * voxel;
  };
  for (int j = 0; j < FloorTiles; ++j)
    for (int i = 0; i < FloorTiles; ++i)
    {
      vtkNew<vtkCubeSource> tile;
      tile->SetBounds(border(i), border(i + 1), border(j), border(j + 1), 0.0, FloorThickness);
      vtkNew<vtkCleanPolyData> welded;
      welded->SetInputConnection(tile->GetOutputPort());
      welded->Update();
      scene->AddInputData(welded->GetOutput());
      scene->SetInputLabel(j * FloorTiles + i, 1);
    }
  const double cell = 1.0 / GridCells;
  for (size_t i = 0; i < statueMeshes().size(); ++i)
  {
    const StatueMesh& statue = statueMeshes()[i];
    vtkSmartPointer<vtkPolyData> mesh = readMesh(std::filesystem::path(meshes) / statue.file);
    // Upright, then its bounds: at the origin, standing on z = 0.
    vtkNew<vtkTransform> upright;
    upright->PostMultiply();
    if (statue.up == 'y')
    {
      upright->RotateX(90.0);
    }
    double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    {
      double x[3];
      upright->TransformPoint(mesh->GetPoint(p), x);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], x[a]);
        hi[a] = std::max(hi[a], x[a]);
      }
    }
    const double width = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    const double scale = std::min(Footprint * cell / width, statue.height * (1.0 - FloorThickness) / (hi[2] - lo[2]));
    const int column = static_cast<int>(i) % GridCells, row = static_cast<int>(i) / GridCells;
    auto place = vtkSmartPointer<vtkTransform>::New();
    place->PostMultiply();
    place->Concatenate(upright);
    place->Translate(-0.5 * (lo[0] + hi[0]), -0.5 * (lo[1] + hi[1]), -lo[2]);
    place->Scale(scale, scale, scale);
    place->Translate((column + 0.5) * cell, (row + 0.5) * cell, FloorThickness);
    scene->AddInputData(mesh);
    scene->SetInputTransform(statueConnection(i), place);
    scene->SetInputLabel(statueConnection(i), static_cast<int>(i) + 2);
  }
  scene->SetPadding(0);
  scene->SetVoxelSize(voxel);
  scene->SetClosingRadius(closingRadius);
  return scene;
}

} // namespace svxtool
