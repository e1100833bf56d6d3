// svx resample STORE OUTPUT [--rate R] [--level L]
#include "Commands.h"
#include "Progress.h"
#include "VolumeFiles.h"

#include "svx/octree/LevelLayout.h"

#include "vtkNew.h"
#include "vtkSplitVoxelReader.h"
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
  int level = -1;
  std::string representation = "split";
  int threads = 0;
};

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
  showProgress(resampler, "resampling");
  resampler->Update();
  throwIfVtkFailed("resampling failed");
  writeVolume(args.output, resampler->GetOutput());
  int dims[3];
  resampler->GetOutput()->GetDimensions(dims);
  std::cout << args.output << ": " << dims[0] << " x " << dims[1] << " x " << dims[2] << " values of the "
            << args.representation << " level "
            << (args.level < 0 ? std::string("(finest)") : std::to_string(args.level)) << "\n";
}
} // namespace

void addResampleCommand(CLI::App& app)
{
  auto args = std::make_shared<ResampleArguments>();
  CLI::App* cmd = app.add_subcommand("resample", "Sample a level of a store back into a volume on the input's grid");
  cmd->add_option("STORE", args->store, "Split-voxel store")->required();
  cmd->add_option("OUTPUT", args->output, "Volume to write: .vti, .mha, .mhd, .nii or .nii.gz")->required();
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
  cmd->add_option("--threads", args->threads, "Worker threads (0: every core)")
    ->capture_default_str()
    ->check(CLI::Range(0, 4096));
  cmd->callback([args] { runResample(*args); });
}

} // namespace svxtool
