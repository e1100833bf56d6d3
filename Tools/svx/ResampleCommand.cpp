// svx resample STORE OUTPUT [--rate R] [--level L]
#include "Commands.h"
#include "Progress.h"
#include "VolumeFiles.h"

#include "svx/Store.h"

#include "vtkNew.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelResampler.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct ResampleArguments
{
  std::string store;
  std::string output;
  int rate = 1;
  int level = 0;
  int threads = 0;
};

void runResample(const ResampleArguments& args)
{
  std::shared_ptr<svx::SplitVoxelVolume> volume;
  try
  {
    volume = std::make_shared<svx::SplitVoxelVolume>(svx::readStore(args.store));
  }
  catch (const svx::StoreError& e)
  {
    throw CommandError{ e.what() };
  }
  if (args.level >= static_cast<int>(volume->levels.size()))
  {
    throw CommandError{ "level " + std::to_string(args.level) + " does not exist; " + args.store + " has " +
      std::to_string(volume->levels.size()) + " level(s)" };
  }
  vtkNew<vtkSplitVoxelImageData> data;
  data->SetSplitVoxelVolume(volume);
  vtkNew<vtkSplitVoxelResampler> resampler;
  resampler->SetInputData(data);
  resampler->SetSamplingRate(args.rate);
  resampler->SetLevel(args.level);
  resampler->SetNumberOfThreads(args.threads);
  showProgress(resampler, "resampling");
  resampler->Update();
  throwIfVtkFailed("resampling failed");
  writeVolume(args.output, resampler->GetOutput());
  int dims[3];
  resampler->GetOutput()->GetDimensions(dims);
  std::cout << args.output << ": " << dims[0] << " x " << dims[1] << " x " << dims[2] << " sharp values of level "
            << args.level << "\n";
}
} // namespace

void addResampleCommand(CLI::App& app)
{
  auto args = std::make_shared<ResampleArguments>();
  CLI::App* cmd = app.add_subcommand("resample", "Sample a store's split voxels back into a volume (sharp values)");
  cmd->add_option("STORE", args->store, "Split-voxel store")->required();
  cmd->add_option("OUTPUT", args->output, "Volume to write: .vti, .mha, .mhd, .nii or .nii.gz")->required();
  cmd->add_option("--rate", args->rate, "Samples per input voxel along each axis (1: the input grid)")
    ->capture_default_str()
    ->check(CLI::Range(1, 16));
  cmd->add_option("--level", args->level, "Level to sample, 0 being the finest")
    ->capture_default_str()
    ->check(CLI::Range(0, 64));
  cmd->add_option("--threads", args->threads, "Worker threads (0: every core)")
    ->capture_default_str()
    ->check(CLI::Range(0, 4096));
  cmd->callback([args] { runResample(*args); });
}

} // namespace svxtool
