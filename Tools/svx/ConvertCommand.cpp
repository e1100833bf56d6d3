// svx convert INPUT OUTPUT --kind labels|intensity [...]
#include "Commands.h"
#include "ConvertVolume.h"
#include "MpiSession.h"
#include "StoreReport.h"
#include "VolumeFiles.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <memory>

namespace svxtool
{

namespace
{
struct ConvertArguments
{
  std::string input;
  std::string output;
  std::string grid;
  ConversionSettings settings;
  bool json = false;
  int piece = -1;
};

/// "0-6" or "0,1,5-9": the values listed, each range's integers.
std::vector<double> parseLabelList(const std::string& list)
{
  std::vector<double> values;
  std::stringstream parts(list);
  std::string part;
  while (std::getline(parts, part, ','))
  {
    const size_t dash = part.find('-', 1);
    try
    {
      size_t used = 0;
      const double first = std::stod(part.substr(0, dash), &used);
      const double last = dash == std::string::npos ? first : std::stod(part.substr(dash + 1));
      if (last < first || last - first > 65536 || (dash == std::string::npos && used != part.size()))
      {
        throw std::invalid_argument(part);
      }
      for (double v = first; v <= last; v += 1.0)
      {
        values.push_back(v);
      }
    }
    catch (const std::exception&)
    {
      throw CLI::ValidationError("--labels", "'" + part + "' is not a value or a range such as 0-6");
    }
  }
  if (values.empty() || values.size() > 65536)
  {
    throw CLI::ValidationError("--labels", "expected 1 to 65536 values, such as 0-6 or 0,1,5-9");
  }
  return values;
}

void runConvert(ConvertArguments& args)
{
  const vtkSmartPointer<vtkAlgorithm> reader = openVolume(args.input, args.grid);
  args.settings.progress = !args.json;
  args.settings.inputName = args.input;
  args.settings.inputDescription = describeFile(args.input) + (args.grid.empty() ? "" : ", grid " + args.grid);
  if (args.piece >= 0 && MpiSession::ranks() > 1)
  {
    throw CommandError{ "under mpirun each rank converts its own piece: leave --piece out" };
  }
  if (args.piece >= 0 && args.settings.pieces < 2)
  {
    throw CommandError{ "--piece needs --pieces N, with N at least 2" };
  }
  if (args.piece < 0 && args.settings.pieces > 1 && MpiSession::ranks() != args.settings.pieces)
  {
    throw CommandError{ "--pieces " + std::to_string(args.settings.pieces) + " needs --piece I, or as many ranks (mpirun -np " +
      std::to_string(args.settings.pieces) + ")" };
  }
  if (args.piece < 0 && MpiSession::ranks() > 1)
  {
    // mpirun -np N svx convert: rank i converts piece i, and the ranks merge the store.
    args.settings.pieces = MpiSession::ranks();
    args.piece = MpiSession::rank();
  }
  args.settings.piece = std::max(0, args.piece);
  args.settings.progress = args.settings.progress && MpiSession::rank() == 0;
  const nlohmann::json report = convertToStore(reader, args.output, args.settings);
  if (MpiSession::rank() != 0)
  {
    return; // rank 0 reports for every rank
  }
  if (args.json)
  {
    std::cout << report.dump(2) << "\n";
    return;
  }
  printReport(std::cout, report);
  const nlohmann::json& c = report["conversion"];
  if (c.contains("piece") && c["outcome"] != "up to date")
  {
    std::cout << "  piece " << c["piece"].get<int>() << " of " << c["pieces"].get<int>() << " converted; once every piece is, "
              << "'svx merge " << args.output << " --pieces " << c["pieces"].get<int>() << "' makes the store\n";
  }
  std::cout << "  converted in " << c["seconds"].get<double>() << " s on " << c["threads"].get<int>() << " thread(s)"
            << (c.contains("ranks") ? " on each of " + std::to_string(c["ranks"].get<int>()) + " ranks" : "") << ", "
            << c["input_mb_per_s"].get<double>() << " MB/s of input; peak memory";
  for (double mib : c["peak_rss_mib"])
  {
    std::cout << " " << static_cast<int>(mib) << " MiB";
  }
  std::cout << "\n";
  if (c.contains("agreement"))
  {
    std::cout << "  resampled at the input voxels: " << 100.0 * c["agreement"].get<double>() << " % equal";
    if (report["kind"] == "intensity")
    {
      std::cout << ", mean absolute error " << c["mean_abs_error"].get<double>() << ", RMS error "
                << c["rms_error"].get<double>();
    }
    std::cout << "\n";
  }
}
} // namespace

void addConvertCommand(CLI::App& app)
{
  auto args = std::make_shared<ConvertArguments>();
  ConversionSettings& s = args->settings;
  CLI::App* cmd = app.add_subcommand("convert",
    "Convert a volume into a split-voxel store: the octree of every level, streamed from the input; run it again "
    "on an unfinished store to resume");
  cmd
    ->add_option("INPUT", args->input,
      std::string("Volume to convert: ") + volumeExtensions() +
        "; or generated:shapes:SIZE or generated:phantom:SIZE (SIZE: N or XxYxZ), an embedded volume made a slab at "
        "a time as it is read, of any size")
    ->required();
  cmd->add_option("OUTPUT", args->output, "Split-voxel store to write (an SQLite file, by convention .svx)")
    ->required();
  cmd->add_option("--grid", args->grid, "Of a .vdb input: the grid to convert (default: the first float grid)");
  cmd->add_option("--kind", s.kind, "What the values are: labels (a segmentation) or intensity (a scan)")
    ->required()
    ->check(CLI::IsMember({ "labels", "intensity" }));
  cmd->add_option("--block", s.fit.blockSize, "N: input voxels per split-voxel edge at the finest level (1, 2, 4, ...)")
    ->capture_default_str()
    ->check(CLI::IsMember({ 1, 2, 4, 8, 16, 32, 64 }));
  cmd->add_option("--overlap", s.fit.overlap, "M: neighbour layers around each block used by the fit")
    ->capture_default_str()
    ->check(CLI::Range(0, 8));
  cmd
    ->add_option("--separation", s.fit.separationThreshold,
      "Classes whose barycentres are closer than this (input voxels) make a uniform voxel")
    ->capture_default_str()
    ->check(CLI::NonNegativeNumber);
  cmd
    ->add_option("--intensity-threshold", s.fit.intensityThreshold,
      "Intensity: 2-means clusters whose means differ by less than this (data units) make a uniform voxel")
    ->capture_default_str()
    ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-iterations", s.fit.maxIterations, "Intensity: cap on 2-means iterations")
    ->capture_default_str()
    ->check(CLI::Range(1, 1000));
  cmd
    ->add_option_function<std::string>(
      "--fit", [args](const std::string& v) { args->settings.fit.statistics = svx::fitStatisticsFromName(v); },
      "Which voxels place each split voxel's boundary: block (its own; keeps thin structures) or window "
      "(block and overlap, the paper's)")
    ->check(CLI::IsMember({ "block", "window" }))
    ->default_str("block");
  cmd
    ->add_option_function<std::string>(
      "--coarse-fit", [args](const std::string& v) { args->settings.fit.coarseFit = svx::coarseFitFromName(v); },
      "Labels: what the levels above the first are fitted to: direct (the input's label statistics under each "
      "cell; keeps thin structures) or hierarchy (the split voxels of the level below, the paper's). Intensities "
      "always use the hierarchy")
    ->check(CLI::IsMember({ "direct", "hierarchy" }))
    ->default_str(svx::coarseFitName(svx::FitParameters{}.coarseFit));
  cmd
    ->add_option_function<std::string>(
      "--intensity-value",
      [args](const std::string& v) { args->settings.fit.intensityValue = svx::intensityValueFromName(v); },
      "Intensities: what each cluster of a split voxel, and each uniform voxel, keeps of its voxels: mean (the "
      "least squared error) or median (the paper's)")
    ->check(CLI::IsMember({ "mean", "median" }))
    ->default_str(svx::intensityValueName(svx::FitParameters{}.intensityValue));
  cmd
    ->add_option_function<std::string>(
      "--plane-placement",
      [args](const std::string& v) { args->settings.fit.planePlacement = svx::planePlacementFromName(v); },
      "Where a split voxel's plane crosses its cell: volume (each side holds its class's share of the cell's "
      "voxels, so that thin structures stay thin at coarse levels) or barycentres (between the classes' "
      "barycentres, divided by their counts: the paper's)")
    ->check(CLI::IsMember({ "volume", "barycentres" }))
    ->default_str(svx::planePlacementName(svx::FitParameters{}.planePlacement));
  cmd->add_option("--brick", s.brickSize, "Cells per brick edge: the unit of storage and of the octree")
    ->capture_default_str()
    ->check(CLI::Range(2, svx::MaxBrickSize));
  cmd->add_flag("--baselines", s.baselines,
    "Also build the nearest (median / most frequent) and trilinear (mean) pyramids, level 0 being the input");
  addThreadsOption(*cmd, s.threads);
  cmd->add_option("--array", s.arrayName, "Point array to convert (default: the active scalars)");
  cmd->add_flag("--verify", s.verify,
    "Sample the finest level at every input voxel and report how many values came back equal (reads the whole input)");
  cmd->add_flag("--force", s.force, "Replace OUTPUT whatever it is, and start over instead of resuming");
  cmd
    ->add_option_function<std::string>(
      "--labels", [args](const std::string& list) { args->settings.labelValues = parseLabelList(list); },
      "Labels: the values the volume holds, as a list of values and ranges (0-6, or 0,1,5-9), when known: the "
      "conversion then does not scan the input for them (a piece converted alone scans the whole input); a value "
      "not listed is an error")
    ->type_name("LIST");
  cmd
    ->add_option("--piece", args->piece,
      "Convert only piece I (from 0) of --pieces: a run of the input's slabs, into OUTPUT.piece-I-of-N; run the "
      "pieces at once (separate processes or machines sharing the folder), then 'svx merge OUTPUT --pieces N'")
    ->check(CLI::NonNegativeNumber);
  cmd
    ->add_option("--pieces", s.pieces,
      "N: convert in N pieces (with --piece). Under 'mpirun -np N svx convert' each rank converts its piece and "
      "the ranks merge the store, without --piece")
    ->check(CLI::Range(1, 4096));
  cmd->add_flag("--json", args->json, "Print the result as JSON (the keys of 'svx info --json' plus 'conversion')");
  cmd->callback([args] { runConvert(*args); });
}

} // namespace svxtool
