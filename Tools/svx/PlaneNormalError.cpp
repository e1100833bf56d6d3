#include "PlaneNormalError.h"

#include "Commands.h"

#include "svx/encoding/PlaneCode.h"
#include "svx/octree/VolumeSource.h"

#include "vtkAppendPolyData.h"
#include "vtkCell.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelReader.h"
#include "vtkStaticCellLocator.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace svxtool
{

nlohmann::json planeNormalError(const std::string& store, vtkSplitVoxelVoxelizer* scene, size_t samplesPerLevel)
{
  // Every mesh where the scene placed it, in one locator.
  vtkNew<vtkAppendPolyData> all;
  for (int c = 0; c < scene->GetNumberOfInputConnections(0); ++c)
  {
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(scene->GetInputConnection(0, c));
    if (vtkAbstractTransform* t = scene->GetInputTransform(c))
    {
      placed->SetTransform(t);
    }
    else
    {
      continue; // the floor: a box on the grid's axes, which any plane finds
    }
    placed->Update();
    all->AddInputData(placed->GetOutput());
  }
  all->Update();
  vtkPolyData* meshes = all->GetOutput();
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(meshes);
  locator->BuildLocator();

  scene->UpdateInformation();
  vtkInformation* info = scene->GetOutputInformation(0);
  const double* origin = info->Get(vtkDataObject::ORIGIN());
  const double voxel = info->Get(vtkDataObject::SPACING())[0];

  vtkNew<vtkSplitVoxelReader> reader;
  reader->SetFileName(store.c_str());
  reader->Update();
  const std::shared_ptr<const svx::VolumeSource> source = reader->GetOutput()->GetVolumeSource();
  if (!source)
  {
    throw CommandError{ "cannot read " + store };
  }
  nlohmann::json levels = nlohmann::json::array();
  vtkNew<vtkGenericCell> cell;
  std::mt19937 rng(12);
  for (int l : source->splitLevels())
  {
    const std::shared_ptr<const svx::SplitVoxelLevel> level = source->splitLevel(l);
    std::vector<size_t> split;
    for (size_t i = 0; i < level->voxels.size(); ++i)
    {
      if (level->voxels[i].isSplit())
      {
        split.push_back(i);
      }
    }
    std::shuffle(split.begin(), split.end(), rng);
    split.resize(std::min(split.size(), samplesPerLevel));
    const double cellSize = level->blockSize * voxel;
    std::vector<double> angles;
    for (size_t i : split)
    {
      const svx::Dims& d = level->dims;
      const glm::dvec3 index(i % size_t(d.x), (i / size_t(d.x)) % size_t(d.y), i / (size_t(d.x) * size_t(d.y)));
      const svx::Plane plane = svx::decodePlane(level->voxels[i].plane);
      const glm::dvec3 n(plane.normal);
      // The cell's centre in the world (voxel v's centre is at origin + v * voxel), and the
      // point of its plane nearest to it.
      const glm::dvec3 centre =
        glm::dvec3(origin[0], origin[1], origin[2]) + ((index + 0.5) * double(level->blockSize) - 0.5) * voxel;
      const glm::dvec3 onPlane = centre - double(plane.offset) * cellSize * n;
      double query[3] = { onPlane.x, onPlane.y, onPlane.z }, closest[3];
      vtkIdType id = -1;
      int sub = 0;
      double distance2 = 0.0;
      locator->FindClosestPoint(query, closest, cell, id, sub, distance2);
      if (id < 0 || std::sqrt(distance2) > 0.87 * cellSize)
      {
        continue; // not a mesh's surface: the floor, or a plane between two statues
      }
      double m[3];
      vtkPolygon::ComputeNormal(meshes->GetCell(id)->GetPoints(), m);
      const double c = std::min(1.0, std::abs(n.x * m[0] + n.y * m[1] + n.z * m[2]));
      angles.push_back(std::acos(c) * 180.0 / M_PI);
    }
    if (angles.empty())
    {
      continue;
    }
    std::sort(angles.begin(), angles.end());
    const auto at = [&](double q) { return angles[std::min(angles.size() - 1, size_t(q * angles.size()))]; };
    levels.push_back({ { "level", l }, { "sampled", angles.size() },
      { "mean_degrees", std::accumulate(angles.begin(), angles.end(), 0.0) / double(angles.size()) },
      { "median_degrees", at(0.5) }, { "p95_degrees", at(0.95) } });
  }
  return levels;
}

} // namespace svxtool
