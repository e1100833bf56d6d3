// svx statues OUTPUT.svx [--size N] [--meshes DIR] [--vdb FILE]
#include "Commands.h"
#include "ConvertVolume.h"
#include "PlaneNormalError.h"
#include "StatueScene.h"
#include "StoreReport.h"
#include "VolumeFiles.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

namespace svxtool
{

namespace
{
struct StatuesArguments
{
  std::string output;
  int size = 512;
  std::string meshes;
  int closing = 0; ///< 0: size / 40, at least 4
  std::string vdb;
  std::string planes = "fit";
  size_t normalSamples = 0;
  int threads = 0;
  bool json = false;
};

std::string defaultMeshes()
{
  const char* data = std::getenv("SVX_DATA_DIR");
  return data ? data : "../shared/data";
}

void runStatues(const StatuesArguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string meshes = args.meshes.empty() ? defaultMeshes() : args.meshes;
  // The scans' holes grow with the resolution: so does the closing that seals them.
  const int closing = args.closing ? args.closing : std::max(4, args.size / 40);
  const vtkSmartPointer<vtkSplitVoxelVoxelizer> scene = statueScene(meshes, args.size, closing);
  ConversionSettings settings;
  settings.kind = "labels";
  settings.threads = args.threads;
  settings.progress = !args.json;
  settings.inputName = "the statue scene";
  // Resumable: the same scene at the same size and closing.
  settings.inputDescription = "statues size " + std::to_string(args.size) + " closing " + std::to_string(closing) +
    (args.planes == "surface" ? " planes surface" : "");
  if (args.planes == "surface")
  {
    settings.surfacePlanes = scene->MakeSurfacePlanes();
    throwIfVtkFailed("cannot voxelize the statues");
  }
  nlohmann::json report = convertToStore(scene, args.output, settings);
  nlohmann::json statues = nlohmann::json::array();
  vtkIdType floor = 0;
  for (int tile = 0; tile < statueConnection(0); ++tile)
  {
    floor += scene->GetMeshVoxels(tile);
  }
  statues.push_back({ { "label", 1 }, { "name", "floor" }, { "voxels", floor } });
  for (size_t i = 0; i < statueMeshes().size(); ++i)
  {
    const int mesh = statueConnection(i);
    statues.push_back(
      { { "label", scene->GetInputLabel(mesh) }, { "name", statueMeshes()[i].name }, { "file", statueMeshes()[i].file },
        { "closed", scene->GetMeshClosed(mesh) }, { "sealed", scene->GetMeshSealed(mesh) },
        { "surface_only", scene->GetMeshSurfaceOnly(mesh) }, { "voxels", scene->GetMeshVoxels(mesh) } });
  }
  report["statues"] = statues;
  report["mask_bytes"] = scene->GetMaskMemory();
  report["closing"] = closing;
  if (!args.vdb.empty())
  {
    if (!scene->WriteVDB(args.vdb.c_str()))
    {
      throw CommandError{ "cannot write " + args.vdb };
    }
    report["vdb_bytes"] = std::filesystem::file_size(args.vdb);
  }
  if (args.normalSamples > 0)
  {
    report["plane_normal_error"] = planeNormalError(args.output, scene, args.normalSamples);
  }
  // The whole scene: voxelized (before the conversion when the planes come from the meshes),
  // converted and, if asked, measured.
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  report["peak_rss_bytes"] = static_cast<size_t>(usage.ru_maxrss) * 1024;
  if (args.json)
  {
    std::cout << report.dump(2) << "\n";
    return;
  }
  printReport(std::cout, report);
  std::cout << "  made in " << report["seconds"].get<double>() << " s (the conversion "
            << report["conversion"]["seconds"].get<double>() << " s), peak RSS "
            << (report["peak_rss_bytes"].get<size_t>() >> 20) << " MiB";
  if (report.contains("vdb_bytes"))
  {
    std::cout << "; the same labels as OpenVDB: " << report["vdb_bytes"].get<size_t>() / 1e6 << " MB";
  }
  for (const nlohmann::json& l : report.value("plane_normal_error", nlohmann::json::array()))
  {
    std::cout << "\n  level " << l["level"].get<int>() << " planes against the meshes: mean "
              << l["mean_degrees"].get<double>() << " deg, 95 % under " << l["p95_degrees"].get<double>() << " deg ("
              << l["sampled"].get<size_t>() << " split voxels)";
  }
  std::cout << "\n"; // a mesh whose holes the closing cannot seal: the voxelizer has warned
}
} // namespace

void addStatuesCommand(CLI::App& app)
{
  auto args = std::make_shared<StatuesArguments>();
  CLI::App* cmd = app.add_subcommand("statues",
    "Voxelize the statue scene (the scanned meshes of ../shared/data standing on a floor, one label each) "
    "straight into a store, streamed");
  cmd->add_option("OUTPUT", args->output, "Store to write (.svx)")->required();
  cmd->add_option("--size", args->size, "Voxels along the scene's width")
    ->capture_default_str()
    ->check(CLI::Range(16, 8192));
  cmd->add_option(
    "--meshes", args->meshes, "The folder holding the mesh_* folders (default: $SVX_DATA_DIR, else ../shared/data)");
  cmd
    ->add_option("--closing", args->closing,
      "Voxels: meshes with holes narrower than twice this are sealed (0, the default: the size / 40, at least 4)")
    ->check(CLI::Range(0, 256));
  cmd->add_option("--vdb", args->vdb, "Also write the labels as an OpenVDB file, to compare sizes");
  cmd
    ->add_option("--planes", args->planes,
      "Where split voxels' planes come from: fit (the labels' barycentres, the paper's) or surface (the meshes': "
      "the direction to the nearest surface point, placed to keep each label's volume)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "fit", "surface" }));
  cmd
    ->add_option("--normal-error", args->normalSamples,
      "K: also measure, at K split voxels of each level, the angle between the plane and the nearest mesh "
      "triangle (JSON: plane_normal_error)")
    ->check(CLI::Range(size_t(1), size_t(100000000)));
  addThreadsOption(*cmd, args->threads);
  cmd->add_flag("--json", args->json,
    "Print the result as JSON (svx info's keys, 'conversion', 'statues', 'seconds', 'peak_rss_bytes', "
    "'vdb_bytes', 'plane_normal_error')");
  cmd->callback([args] { runStatues(*args); });
}

} // namespace svxtool
