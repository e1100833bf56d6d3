// svx merge OUTPUT --pieces N: the store from its pieces (svx convert --piece I --pieces N).
#include "Commands.h"
#include "Progress.h"
#include "StoreReport.h"

#include "svx/store/Store.h"
#include "svx/store/StorePieces.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct MergeArguments
{
  std::string output;
  int pieces = 2;
  int threads = 0;
  bool json = false;
};

void runMerge(const MergeArguments& args)
{
  svx::TaskOptions options;
  options.threads = args.threads;
  if (!args.json)
  {
    options.progress = progressPrinter("merging");
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string outcome = svx::mergeStorePieces(args.output, args.pieces, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json report = storeReport(args.output, svx::readStoreInfo(args.output));
  report["merge"] = { { "outcome", outcome }, { "pieces", args.pieces }, { "seconds", seconds } };
  if (args.json)
  {
    std::cout << report.dump(2) << "\n";
    return;
  }
  printReport(std::cout, report);
  std::cout << "  " << outcome << " from " << args.pieces << " pieces in " << seconds << " s\n";
}
} // namespace

void addMergeCommand(CLI::App& app)
{
  auto args = std::make_shared<MergeArguments>();
  CLI::App* cmd = app.add_subcommand("merge",
    "Make a store from the pieces that 'svx convert --piece I --pieces N' wrote beside it (OUTPUT.piece-I-of-N), "
    "then remove them; run it again to resume");
  cmd->add_option("OUTPUT", args->output, "The store the pieces are of")->required();
  cmd->add_option("--pieces", args->pieces, "N: how many pieces the conversion was split in")
    ->required()
    ->check(CLI::Range(1, 4096));
  addThreadsOption(*cmd, args->threads);
  cmd->add_flag("--json", args->json, "Print the result as JSON (the keys of 'svx info --json' plus 'merge')");
  cmd->callback([args] { runMerge(*args); });
}

} // namespace svxtool
