// svx info FILE [--json] [--check]
#include "Commands.h"
#include "StoreReport.h"
#include "VolumeFiles.h"

#include "Progress.h"

#include "svx/store/Store.h"
#include "svx/store/StoreReader.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct InfoArguments
{
  std::string file;
  std::string grid;
  bool json = false;
  bool check = false;
};

void runInfo(const InfoArguments& args)
{
  nlohmann::json report;
  if (svx::isStorePath(args.file) || args.check)
  {
    try
    {
      svx::StoreReader reader(args.file);
      report = storeReport(args.file, reader.info());
      if (args.check)
      {
        svx::TaskOptions options;
        if (!args.json)
        {
          options.progress = progressPrinter("checking");
        }
        const auto start = std::chrono::steady_clock::now();
        const size_t bricks = reader.check(options);
        report["check"] = { { "bricks", bricks }, { "intact", true },
          { "seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() } };
      }
    }
    catch (const svx::StoreError& e)
    {
      throw CommandError{ e.what() };
    }
  }
  else
  {
    report = imageReport(args.file, readVolume(args.file, args.grid));
  }
  if (args.json)
  {
    std::cout << report.dump(2) << "\n";
  }
  else
  {
    printReport(std::cout, report);
    if (report.contains("check"))
    {
      std::cout << "  check: all " << report["check"]["bricks"].get<size_t>()
                << " bricks intact (checksums and value codes verified)\n";
    }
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
  cmd->add_option("--grid", args->grid, "Of a .vdb file: the grid to describe (default: the first float grid)");
  cmd->add_flag("--json", args->json,
    "Print JSON: dims, kind, complete, file_bytes, and levels (finest first) with split_fraction, bytes, bricks, "
    "uniform_bricks");
  cmd->add_flag("--check", args->check,
    "Decode every brick of a store and verify its checksums and values; a damaged brick is an error naming its "
    "level and position (exit status 1)");
  cmd->callback([args] { runInfo(*args); });
}

} // namespace svxtool
