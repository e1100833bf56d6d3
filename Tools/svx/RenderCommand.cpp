// svx render INPUT -o out.png [...]: the ray caster (CUDA or the CPU reference) on a store or a volume.
#include "Commands.h"
#include "RenderView.h"
#include "VolumeFiles.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <regex>

namespace svxtool
{

namespace
{
struct RenderArguments
{
  RenderRequest request;
  std::string size = "800x600";
  bool json = false;
};

void runRender(RenderArguments& args)
{
  std::smatch m;
  if (!std::regex_match(args.size, m, std::regex("([0-9]+)x([0-9]+)")))
  {
    throw CommandError{ "--size takes WIDTHxHEIGHT, got '" + args.size + "'" };
  }
  args.request.width = std::stoi(m[1]);
  args.request.height = std::stoi(m[2]);
  if (args.request.width < 1 || args.request.height < 1 || args.request.width > 16384 || args.request.height > 16384)
  {
    throw CommandError{ "--size must be between 1x1 and 16384x16384" };
  }
  const nlohmann::json report = renderToFiles(args.request);
  if (args.json)
  {
    std::cout << report.dump(2) << "\n";
    return;
  }
  std::cout << args.request.output << ": " << args.size << ", " << args.request.mode << ", "
            << report["cut_bricks"].get<size_t>() << " bricks in the cut (" << report["bricks_touched"].get<size_t>()
            << " touched), " << report["render_ms_median"].get<double>() << " ms per frame\n";
}
} // namespace

void addRenderCommand(CLI::App& app)
{
  auto args = std::make_shared<RenderArguments>();
  CLI::App* cmd = app.add_subcommand("render",
    "Render a store or a volume with the ray caster (CUDA where a device is present, else the CPU reference)");
  cmd
    ->add_option(
      "INPUT", args->request.input, std::string("A store, or a volume (converted in memory): ") + volumeExtensions())
    ->required();
  cmd->add_option("--grid", args->request.grid, "Of a .vdb input: the grid to render (default: the first float grid)");
  cmd
    ->add_option(
      "-o,--output", args->request.output, "Image to write: .png (8-bit RGB over black) or .exr (float RGBA)")
    ->required();
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd
    ->add_option(
      "--mode", args->request.mode, "split voxels, or the nearest or linear pyramid (a store with --baselines)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "split", "nearest", "linear" }));
  cmd
    ->add_option("--blend", args->request.blend,
      "How a ray's samples make its pixel, as vtkVolumeMapper's blend modes: composite, the maximum or minimum "
      "value through the transfer function, or the gray level of the average or the sum of the samples' opacity "
      "times their normalised value")
    ->capture_default_str()
    ->check(CLI::IsMember({ "composite", "maximum", "minimum", "average", "additive" }));
  cmd
    ->add_option("--split-reconstruction", args->request.reconstruction,
      "Split mode, intensities: smooth (values blended between neighbouring cells, never across a plane) or "
      "constant (the paper's)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "smooth", "constant" }));
  cmd
    ->add_option("--split-shading", args->request.shading,
      "Split mode: gradient (of the cells' mean values; labels: planes), planes (uniform cells too, with a boundary "
      "plane next to them) or paper (split cells with their plane, uniform cells unshaded)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "gradient", "planes", "paper" }));
  cmd
    ->add_option("--edge-width", args->request.edgeWidth,
      "Split mode, intensities: split cells join their two values by a ramp this many input voxels wide across "
      "their plane (0: a sharp step, the paper's)")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 64.0));
  cmd
    ->add_option("--full-shading-gradient", args->request.fullShadingGradient,
      "Gradient, in data units per voxel, from which samples are fully shaded (weaker ones blend towards "
      "unshaded); 0: full wherever there is a gradient; negative: 1/16 of the range (intensities)")
    ->capture_default_str();
  cmd
    ->add_option("--samples-per-cell", args->request.samplesPerCell,
      "Samples per cell edge where values vary inside cells (linear mode, the smooth field; a split cell's "
      "edge ramp takes one per voxel)")
    ->capture_default_str()
    ->check(CLI::Range(0.25, 64.0));
  cmd
    ->add_option("--image-step", args->request.imageStep,
      "Pixels between the rays of the first image grid, refined where neighbouring rays differ (0: the largest "
      "power of two within --tolerance, at most 16; 1: a ray per pixel)")
    ->capture_default_str()
    ->check(CLI::Range(0, 16));
  cmd
    ->add_option("--image-threshold", args->request.imageThreshold,
      "Colour difference (0 to 1, premultiplied) between neighbouring rays of the image grid above which the "
      "pixels between them get their own rays")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 1.0));
  cmd
    ->add_option(
      "--tolerance", args->request.tolerance, "Refine the octree while a cell projects larger than this many pixels")
    ->capture_default_str()
    ->check(CLI::PositiveNumber);
  cmd
    ->add_option("--level", args->request.level,
      "Render level L everywhere (cells of 2^L voxels; 0, the input, for nearest and linear, and for split "
      "voxels of a store converted with --baselines)")
    ->check(CLI::Range(0, 30));
  cmd->add_flag("!--no-input-level", args->request.inputLevel,
    "Split voxels of intensities: draw the split levels only, not the input level beneath them (a store converted "
    "with --baselines keeps it) where level-1 cells project larger than the tolerance");
  cmd->add_option("--azimuth", args->request.azimuth, "Camera azimuth in degrees, after resetting it to the volume")
    ->capture_default_str();
  cmd->add_option("--elevation", args->request.elevation, "Camera elevation in degrees")->capture_default_str();
  cmd->add_option("--zoom", args->request.zoom, "Camera zoom factor")
    ->capture_default_str()
    ->check(CLI::PositiveNumber);
  cmd->add_option("--tf", args->request.transferFunction,
    "Transfer function JSON: {\"unit_distance\": u, \"shade\": true, \"color\": [[x, r, g, b], ...], \"opacity\": "
    "[[x, a], ...]} or {\"unit_distance\": u, \"labels\": {\"<label>\": [r, g, b, a], ...}} (default: colours per "
    "label, or a ramp over the intensity range)");
  cmd->add_option("--save-tf", args->request.saveTransferFunction,
    "Write the transfer function used (the default, or --tf's) to this JSON file, in --tf's format");
  cmd->add_option("--id-map", args->request.idMap,
    "16-bit PNG of the value + 1 where each ray's opacity first reaches 0.5 (0 where it never does)");
  cmd
    ->add_option("--frames", args->request.frames,
      "Render this many frames orbiting 360/K degrees of azimuth each, after a "
      "warm-up frame (the image is the warm-up's)")
    ->capture_default_str()
    ->check(CLI::Range(0, 100000));
  addThreadsOption(*cmd, args->request.threads);
  cmd->add_option("--kind", args->request.kind, "For a volume input: labels or intensity")
    ->capture_default_str()
    ->check(CLI::IsMember({ "labels", "intensity" }));
  cmd
    ->add_option("--budget", args->request.budget,
      "MiB the brick cache may hold (0: a quarter of the machine's memory, at most 4096); a cut that does not "
      "fit is drawn coarser, with a warning")
    ->capture_default_str()
    ->check(CLI::Range(0, 1 << 30));
  cmd->add_flag("--progressive", args->request.progressive,
    "Frames do not wait for bricks: the first view is drawn again as they arrive until its cut is complete "
    "(frames_until_complete), and the orbit's frames draw what is resident (the default waits for every brick)");
  cmd
    ->add_option("--backend", args->request.backend,
      "Where rays are cast: cuda (an error without a CUDA device or a build with CUDA), cpu, or auto (CUDA "
      "when a device is present)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "auto", "cpu", "cuda" }));
  cmd
    ->add_option("--device-budget", args->request.deviceBudget,
      "MiB the device's brick pool may hold (0: half its free memory); the cut fits both budgets")
    ->capture_default_str()
    ->check(CLI::Range(0, 1 << 30));
  cmd->add_flag("--json", args->json,
    "Print the timings (render_ms_median, cut_ms_median, frames_ms, first_frame_ms, complete_frame_ms), the cut "
    "(cut_bricks, "
    "cut_voxels, bricks_touched), the brick cache (budget_bytes, resident_bytes_peak, bricks_loaded, "
    "bricks_evicted, frames_until_complete, complete, frames_bricks_loaded, coarsened, tolerance_used), "
    "the device (backend, device_name, device_budget_bytes, bytes_uploaded, kernel_ms_median), peak_rss_bytes and "
    "threads as JSON");
  cmd->callback([args] { runRender(*args); });
}

} // namespace svxtool
