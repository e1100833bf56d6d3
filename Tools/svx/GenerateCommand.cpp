// svx generate shapes|phantom OUTPUT [--size N]
#include "Commands.h"
#include "GeneratedVolumes.h"
#include "VolumeFiles.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct GenerateArguments
{
  std::string name;
  std::string output;
  std::vector<int> size{ 128 };
  double noise = 3.0;
};

svx::Dims dimsOf(const std::vector<int>& size)
{
  return size.size() == 1 ? svx::Dims(size[0]) : svx::Dims(size[0], size[1], size[2]);
}
} // namespace

void addGenerateCommand(CLI::App& app)
{
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* cmd = app.add_subcommand("generate", "Write one of the embedded default volumes to a file");
  cmd
    ->add_option("VOLUME", args->name,
      "shapes: labels 0-6 (sphere, box, cylinder, torus, thin plate, cone); "
      "phantom: the 3-D Shepp-Logan head, 8-bit intensities")
    ->required()
    ->check(CLI::IsMember({ "shapes", "phantom" }));
  cmd
    ->add_option("OUTPUT", args->output,
      "Volume to write: .vti, .mha, .mhd, .nii or .nii.gz (.mhd, a header beside an uncompressed .raw, is "
      "written a slab at a time: for volumes larger than memory)")
    ->required();
  cmd->add_option("--size", args->size, "Voxels per axis: one number (a cube) or three")
    ->capture_default_str()
    ->expected(1, 3)
    ->check(CLI::Range(1, 4096));
  cmd->add_option("--noise", args->noise, "phantom: standard deviation of the added Gaussian noise")
    ->capture_default_str()
    ->check(CLI::NonNegativeNumber);
  cmd->callback(
    [args]
    {
      if (args->size.size() == 2)
      {
        throw CommandError{ "--size takes one number or three" };
      }
      const std::string& out = args->output;
      if (out.size() > 4 && out.compare(out.size() - 4, 4, ".mhd") == 0)
      {
        // A header and a raw file, written a slab at a time: any size the disk holds.
        streamGeneratedVolume(args->name, dimsOf(args->size), args->noise, out);
      }
      else
      {
        writeVolume(out, generateVolume(args->name, dimsOf(args->size), args->noise));
      }
      std::cout << args->output << ": " << args->name << " (" << generatedKind(args->name) << ")\n";
    });
}

} // namespace svxtool
