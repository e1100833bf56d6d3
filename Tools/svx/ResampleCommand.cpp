// svx resample STORE OUTPUT [--rate R] [--level L] [--mode M]; svx export is the same command
#include "Commands.h"
#include "Progress.h"
#include "VolumeFiles.h"

#include "svx/octree/LevelLayout.h"
#include "svx/vdb/VdbFile.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelReader.h"
#include "vtkSplitVoxelResampler.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <vector>

namespace svxtool
{

namespace
{
struct ResampleArguments
{
  std::string store;
  std::string output;
  int rate = 1;
  int level = -1;
  std::string representation = "split";
  int threads = 0;
};

bool isVdb(const std::string& path)
{
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".vdb") == 0;
}

/// Samples slab by slab into a VDB grid (an int32 grid "labels" for labels, else a float
/// "density"), so that a level larger than memory exports in bounded memory. Returns the dims.
svx::Dims exportVdb(vtkSplitVoxelResampler* resampler, bool labels, const std::string& path)
{
  resampler->UpdateInformation();
  throwIfVtkFailed("resampling failed");
  int whole[6];
  resampler->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  svx::vdb::VdbGridLayout layout;
  layout.name = labels ? "labels" : "density";
  layout.type = labels ? svx::ScalarType::Int32 : svx::ScalarType::Float32;
  layout.dims = svx::Dims(whole[1] - whole[0] + 1, whole[3] - whole[2] + 1, whole[5] - whole[4] + 1);
  const size_t slice = size_t(layout.dims.x) * size_t(layout.dims.y);
  const int slab = static_cast<int>(std::clamp<size_t>((size_t(64) << 20) / (4 * slice), 1, size_t(layout.dims.z)));
  std::unique_ptr<svx::vdb::VdbGridWriter> writer;
  std::vector<float> floats;
  std::vector<int32_t> ints;
  const auto progress = progressPrinter("exporting");
  for (int z = 0; z < layout.dims.z; z += slab)
  {
    const int z1 = std::min(z + slab, layout.dims.z);
    int extent[6] = { whole[0], whole[1], whole[2], whole[3], whole[4] + z, whole[4] + z1 - 1 };
    resampler->UpdateExtent(extent);
    throwIfVtkFailed("resampling failed");
    vtkImageData* image = resampler->GetOutput();
    if (!writer)
    {
      const double* origin = image->GetOrigin();
      const double* spacing = image->GetSpacing();
      layout.origin = glm::dvec3(origin[0], origin[1], origin[2]) +
        glm::dvec3(whole[0], whole[2], whole[4]) * glm::dvec3(spacing[0], spacing[1], spacing[2]);
      layout.spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
      writer = std::make_unique<svx::vdb::VdbGridWriter>(layout);
    }
    vtkDataArray* values = image->GetPointData()->GetScalars();
    const vtkIdType n = static_cast<vtkIdType>(slice * size_t(z1 - z));
    const auto add = [&](auto& buffer)
    {
      using T = typename std::decay_t<decltype(buffer)>::value_type;
      buffer.resize(size_t(n));
      for (vtkIdType i = 0; i < n; ++i)
      {
        buffer[size_t(i)] = static_cast<T>(values->GetTuple1(i));
      }
      writer->addSlab(z, z1, buffer.data());
    };
    labels ? add(ints) : add(floats);
    if (progress)
    {
      progress(double(z1) / layout.dims.z);
    }
  }
  try
  {
    writer->write(path);
  }
  catch (const svx::vdb::VdbError& e)
  {
    throw CommandError{ e.what() };
  }
  return layout.dims;
}

void runResample(const ResampleArguments& args)
{
  vtkNew<vtkSplitVoxelReader> reader;
  reader->SetFileName(args.store.c_str());
  vtkNew<vtkSplitVoxelResampler> resampler;
  resampler->SetInputConnection(reader->GetOutputPort());
  resampler->SetSamplingRate(args.rate);
  resampler->SetLevel(args.level);
  resampler->SetRepresentation(static_cast<int>(svx::representationFromName(args.representation)));
  resampler->SetNumberOfThreads(args.threads);
  svx::Dims dims;
  if (isVdb(args.output))
  {
    reader->Update();
    throwIfVtkFailed("cannot read " + args.store);
    dims = exportVdb(resampler, reader->GetOutput()->GetKind() == "labels", args.output);
  }
  else
  {
    showProgress(resampler, "resampling");
    resampler->Update();
    throwIfVtkFailed("resampling failed");
    writeVolume(args.output, resampler->GetOutput());
    resampler->GetOutput()->GetDimensions(&dims.x);
  }
  std::cout << args.output << ": " << dims.x << " x " << dims.y << " x " << dims.z << " values of the "
            << args.representation << " level "
            << (args.level < 0 ? std::string("(finest)") : std::to_string(args.level)) << "\n";
}
} // namespace

void addResampleCommand(CLI::App& app)
{
  auto args = std::make_shared<ResampleArguments>();
  CLI::App* cmd = app.add_subcommand("resample",
    "Sample a level of a store back into a volume on the input's grid (also 'svx export'); a .vdb output is an "
    "OpenVDB grid, int32 'labels' or float 'density', written slab by slab");
  cmd->alias("export");
  cmd->add_option("STORE", args->store, "Split-voxel store")->required();
  cmd->add_option("OUTPUT", args->output, "Volume to write: .vti, .mha, .mhd, .nii, .nii.gz or .vdb")->required();
  cmd->add_option("--rate", args->rate, "Samples per input voxel along each axis (1: the input grid)")
    ->capture_default_str()
    ->check(CLI::Range(1, 16));
  cmd->add_option("--level", args->level, "Level L to sample (cells of 2^L voxels); -1: the finest")
    ->capture_default_str()
    ->check(CLI::Range(-1, 30));
  cmd
    ->add_option("--mode", args->representation,
      "split (sharp split-voxel values), nearest or linear (the pyramids of a store built with --baselines)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "split", "nearest", "linear" }));
  addThreadsOption(*cmd, args->threads);
  cmd->callback([args] { runResample(*args); });
}

} // namespace svxtool
