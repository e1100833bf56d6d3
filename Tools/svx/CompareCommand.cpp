// svx compare A B [--threshold T] [--channels N] [--json]
#include "Commands.h"

#include "svx/imageio/ImageComparison.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct CompareArguments
{
  std::string first;
  std::string second;
  double threshold = 8.0;
  int channels = 3;
  bool json = false;
};

void runCompare(const CompareArguments& args)
{
  svx::imageio::ImageDifference d;
  try
  {
    d = svx::imageio::compareImages(args.first, args.second, args.threshold / 255.0, args.channels);
  }
  catch (const svx::imageio::ImageComparisonError& e)
  {
    throw CommandError{ e.what() };
  }
  // On an 8-bit scale, as the threshold is given.
  const double largest = 255.0 * d.largestDifference;
  if (args.json)
  {
    nlohmann::json report = { { "width", d.width }, { "height", d.height }, { "channels", d.channels },
      { "psnr_db", std::isinf(d.psnr) ? nlohmann::json(nullptr) : nlohmann::json(d.psnr) },
      { "rms_difference", 255.0 * d.rmsDifference }, { "largest_difference", largest }, { "threshold", args.threshold },
      { "pixels_over", d.pixelsOver }, { "fraction_over", d.fractionOver } };
    std::cout << report.dump(2) << "\n";
    return;
  }
  std::cout << d.width << " x " << d.height << ", " << d.channels << " channel(s): PSNR "
            << (std::isinf(d.psnr) ? std::string("infinite (equal)") : std::to_string(d.psnr) + " dB")
            << ", largest difference " << largest << " of 255, " << d.pixelsOver << " pixel(s) ("
            << 100.0 * d.fractionOver << " %) differ by more than " << args.threshold << "\n";
}
} // namespace

void addCompareCommand(CLI::App& app)
{
  auto args = std::make_shared<CompareArguments>();
  CLI::App* cmd = app.add_subcommand("compare",
    "Compare two images (PNG, EXR, TIFF, ...) through OpenImageIO: PSNR, largest difference and how many pixels "
    "differ by more than a threshold, on an 8-bit scale");
  cmd->add_option("A", args->first, "An image")->required();
  cmd->add_option("B", args->second, "An image of the same size")->required();
  cmd->add_option("--threshold", args->threshold, "A pixel differs when a channel differs by more than this (of 255)")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 255.0));
  cmd->add_option("--channels", args->channels, "How many channels to compare, from the first (3: colour, not alpha)")
    ->capture_default_str()
    ->check(CLI::Range(1, 64));
  cmd->add_flag("--json", args->json,
    "Print width, height, channels, psnr_db (null when equal), rms_difference, largest_difference, threshold, "
    "pixels_over and fraction_over as JSON");
  cmd->callback([args] { runCompare(*args); });
}

} // namespace svxtool
