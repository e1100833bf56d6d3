// svx demo: the main job on the embedded default volumes.
#include "Commands.h"
#include "ConvertVolume.h"
#include "GeneratedVolumes.h"
#include "RenderView.h"
#include "StoreReport.h"

#include <CLI/CLI.hpp>

#include "vtkNew.h"
#include "vtkTrivialProducer.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct DemoArguments
{
  int size = 128;
  std::string outputDir = "svx-demo";
  int threads = 0;
  bool json = false;
};

void runDemo(const DemoArguments& args)
{
  std::filesystem::create_directories(args.outputDir);
  nlohmann::json results = nlohmann::json::array();
  for (const std::string name : { "shapes", "phantom" })
  {
    ConversionSettings settings;
    settings.kind = generatedKind(name);
    settings.threads = args.threads;
    settings.verify = true;
    settings.progress = false;
    settings.inputName = "the generated " + name;
    settings.inputDescription = "svx demo " + name + " " + std::to_string(args.size);
    const std::string store = (std::filesystem::path(args.outputDir) / (name + ".svx")).string();
    vtkNew<vtkTrivialProducer> volume;
    volume->SetOutput(generateVolume(name, svx::Dims(args.size)));
    nlohmann::json report = convertToStore(volume, store, settings);
    report["name"] = name;
    const std::string image = (std::filesystem::path(args.outputDir) / (name + ".png")).string();
    report["render"] = renderDefaultView(store, image, args.threads);
    results.push_back(report);
  }
  if (args.json)
  {
    std::cout << results.dump(2) << "\n";
    return;
  }
  std::cout << "Split-voxel demo: the embedded default volumes, " << args.size << "^3 voxels each.\n\n";
  for (const nlohmann::json& r : results)
  {
    printReport(std::cout, r);
    const nlohmann::json& c = r["conversion"];
    const nlohmann::json& level = r["levels"][0];
    std::cout << std::fixed << std::setprecision(2) << "  kept: " << 100.0 * c["agreement"].get<double>()
              << " % of the voxels exactly";
    if (r["kind"] == "intensity")
    {
      std::cout << " (mean absolute error " << c["mean_abs_error"].get<double>() << " of 255)";
    }
    std::cout << " at level " << level["level"].get<int>() << ", whose "
              << 100.0 * level["bytes"].get<double>() / r["raw_bytes"].get<double>() << " % of the raw bytes are "
              << 100.0 * level["stored_bytes"].get<double>() / r["raw_bytes"].get<double>() << " % stored\n\n";
    std::cout.unsetf(std::ios::fixed);
  }
  for (const nlohmann::json& r : results)
  {
    const bool cuda = r["render"].value("backend", "cpu") == "cuda";
    std::cout << "Rendered " << r["render"]["image"].get<std::string>() << " (800 x 600, "
              << (cuda ? "the CUDA ray caster, " : "the CPU reference ray caster, ") << std::fixed
              << std::setprecision(0) << r["render"]["render_ms_median"].get<double>() << " ms).\n";
    std::cout.unsetf(std::ios::fixed);
  }
  std::cout << "Stores written to " << args.outputDir << "/ (inspect them with 'svx info', "
            << "'svx render', 'svx resample' or the sqlite3 shell).\n";
}
} // namespace

void addDemoCommand(CLI::App& app)
{
  auto args = std::make_shared<DemoArguments>();
  CLI::App* cmd = app.add_subcommand("demo",
    "Convert the embedded default volumes (a labelled shapes scene and the Shepp-Logan phantom) and report "
    "what the split voxels kept");
  cmd->add_option("--size", args->size, "Voxels per axis of the generated volumes")
    ->capture_default_str()
    ->check(CLI::Range(8, 1024));
  cmd->add_option("--output-dir", args->outputDir, "Where to write the stores")->capture_default_str();
  addThreadsOption(*cmd, args->threads);
  cmd->add_flag("--json", args->json, "Print the results as a JSON list of reports");
  cmd->callback([args] { runDemo(*args); });
}

} // namespace svxtool
