// svx info FILE [--json]
#include "Commands.h"
#include "StoreReport.h"
#include "VolumeFiles.h"

#include "svx/Store.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct InfoArguments
{
  std::string file;
  bool json = false;
};

void runInfo(const InfoArguments& args)
{
  nlohmann::json report;
  if (svx::looksLikeSqlite(args.file))
  {
    try
    {
      report = storeReport(args.file, svx::readStoreInfo(args.file));
    }
    catch (const svx::StoreError& e)
    {
      throw CommandError{ e.what() };
    }
  }
  else
  {
    report = imageReport(args.file, readVolume(args.file));
  }
  if (args.json)
  {
    std::cout << report.dump(2) << "\n";
  }
  else
  {
    printReport(std::cout, report);
  }
}
} // namespace

void addInfoCommand(CLI::App& app)
{
  auto args = std::make_shared<InfoArguments>();
  CLI::App* cmd =
    app.add_subcommand("info", "Describe a split-voxel store (levels, split fractions, bytes) or a volume");
  cmd
    ->add_option(
      "FILE", args->file, std::string("A store written by 'svx convert', or a volume: ") + volumeExtensions())
    ->required();
  cmd->add_flag("--json", args->json,
    "Print JSON: dims, kind, complete, file_bytes, and levels (finest first) with split_fraction, bytes, bricks, "
    "uniform_bricks");
  cmd->callback([args] { runInfo(*args); });
}

} // namespace svxtool
