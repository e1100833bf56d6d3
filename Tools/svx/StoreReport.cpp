#include "StoreReport.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSplitVoxelScalarTypes.h"

#include <iomanip>

namespace svxtool
{

using nlohmann::json;

namespace
{
json triple(const glm::dvec3& v)
{
  return json::array({ v.x, v.y, v.z });
}

json triple(const svx::Dims& v)
{
  return json::array({ v.x, v.y, v.z });
}

std::string megabytes(double bytes)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(bytes < 1e5 ? 3 : 1) << bytes / 1e6 << " MB";
  return s.str();
}
} // namespace

json storeReport(const std::string& path, const svx::StoreInfo& info)
{
  const svx::VolumeInfo& v = info.volume;
  json report = {
    { "format", "splitvoxel-store" },
    { "file", path },
    { "file_bytes", info.fileBytes },
    { "schema_version", info.schemaVersion },
    { "complete", info.complete },
    { "dims", triple(v.dims) },
    { "spacing", triple(v.spacing) },
    { "origin", triple(v.origin) },
    { "scalar_type", svx::scalarTypeName(v.scalarType) },
    { "kind", svx::volumeKindName(v.kind()) },
    { "value_bytes", v.codec.valueBytes() },
    { "fit",
      { { "block", v.fit.blockSize }, { "overlap", v.fit.overlap },
        { "separation_threshold", v.fit.separationThreshold }, { "intensity_threshold", v.fit.intensityThreshold },
        { "max_iterations", v.fit.maxIterations }, { "statistics", svx::fitStatisticsName(v.fit.statistics) },
        { "coarse_fit", svx::coarseFitName(v.fit.coarseFit) },
        { "intensity_value", svx::intensityValueName(v.fit.intensityValue) },
        { "plane_placement", svx::planePlacementName(v.fit.planePlacement) } } },
    { "brick_size", info.brickSize },
    { "raw_bytes", svx::voxelCount(v.dims) * static_cast<size_t>(svx::scalarTypeBytes(v.scalarType)) },
  };
  if (v.kind() == svx::VolumeKind::Labels)
  {
    report["label_count"] = v.codec.codeCount();
  }
  else
  {
    report["codec"] = { { "offset", v.codec.offset() }, { "scale", v.codec.scale() }, { "exact", v.codec.isExact() } };
  }
  const int valueBytes = v.codec.valueBytes();
  const auto levelsOf = [&](svx::Representation r)
  {
    json out = json::array();
    size_t bytes = 0, stored = 0;
    for (const svx::LevelSummary& level : info.levels)
    {
      if (level.representation != r)
        continue;
      const size_t cellBytes = r == svx::Representation::Split ? 4 + 2 * valueBytes : valueBytes;
      out.push_back({
        { "level", level.level },
        { "block", 1 << level.level },
        { "dims", triple(level.dims) },
        { "voxels", level.cells() },
        { "split_voxels", level.splitVoxels },
        { "split_fraction", level.splitFraction() },
        { "uniform_fraction", 1.0 - level.splitFraction() },
        { "bytes", level.cells() * cellBytes },
        { "stored_bytes", level.storedBytes },
        { "bricks", level.bricks },
        { "uniform_bricks", level.uniformBricks },
        { "empty_bricks", level.emptyBricks },
      });
      bytes += level.cells() * cellBytes;
      stored += level.storedBytes;
    }
    const double raw = static_cast<double>(report["raw_bytes"].get<size_t>());
    return std::make_pair(out,
      json{ { "bytes", bytes }, { "stored_bytes", stored },
        { "compression_ratio", stored ? raw / static_cast<double>(stored) : 0.0 } });
  };
  auto [split, octree] = levelsOf(svx::Representation::Split);
  report["levels"] = split;
  report["octree"] = octree;
  report["baselines"] = nullptr;
  if (info.baselines)
  {
    json baselines;
    for (svx::Representation r : { svx::Representation::Nearest, svx::Representation::Linear })
    {
      auto [levels, totals] = levelsOf(r);
      totals["levels"] = levels;
      baselines[svx::representationName(r)] = totals;
    }
    report["baselines"] = baselines;
  }
  if (!info.complete)
  {
    report["progress"] = { { "rows_done", info.progress.rowsDone } };
  }
  return report;
}

json imageReport(const std::string& path, vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3];
  double origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  double range[2] = { 0, 0 };
  scalars->GetRange(range, 0);
  // The store's type names where the core takes the type, VTK's otherwise.
  std::string type = scalars->GetDataTypeAsString();
  vtkSplitVoxelScalarTypes::Dispatch(
    scalars->GetDataType(), [&](auto zero) { type = svx::scalarTypeName(svx::scalarTypeOf<decltype(zero)>()); });
  return {
    { "format", "image" },
    { "file", path },
    { "dims", { dims[0], dims[1], dims[2] } },
    { "spacing", { spacing[0], spacing[1], spacing[2] } },
    { "origin", { origin[0], origin[1], origin[2] } },
    { "scalar_type", type },
    { "components", scalars->GetNumberOfComponents() },
    { "range", { range[0], range[1] } },
    { "kind", nullptr },
    { "levels", json::array() },
  };
}

void printReport(std::ostream& out, const json& r)
{
  const auto dims = [](const json& d)
  {
    return std::to_string(d[0].get<long>()) + " x " + std::to_string(d[1].get<long>()) + " x " +
      std::to_string(d[2].get<long>());
  };
  out << r["file"].get<std::string>() << "\n";
  if (r["format"] == "image")
  {
    out << "  volume " << dims(r["dims"]) << " " << r["scalar_type"].get<std::string>() << ", range "
        << r["range"][0].get<double>() << " to " << r["range"][1].get<double>() << "\n";
    return;
  }
  out << "  " << r["kind"].get<std::string>() << " volume " << dims(r["dims"]) << " "
      << r["scalar_type"].get<std::string>() << " (" << megabytes(r["raw_bytes"].get<double>()) << " raw)";
  if (r.contains("label_count"))
  {
    out << ", " << r["label_count"].get<int>() << " labels";
  }
  out << "\n  fit: block " << r["fit"]["block"].get<int>() << ", overlap " << r["fit"]["overlap"].get<int>()
      << ", coarse levels from the " << (r["fit"]["coarse_fit"] == "direct" ? "input's statistics" : "level below");
  if (r["kind"] == "intensity")
  {
    out << ", values the clusters' " << r["fit"]["intensity_value"].get<std::string>() << "s";
  }
  out << ", planes placed by " << r["fit"]["plane_placement"].get<std::string>();
  out << "; split voxels of " << 4 + 2 * r["value_bytes"].get<int>() << " bytes\n";
  out << "  store: " << megabytes(r["file_bytes"].get<double>()) << (r["complete"].get<bool>() ? "" : " (INCOMPLETE)")
      << ", bricks of " << r["brick_size"].get<int>() << "^3\n";
  for (const json& level : r["levels"])
  {
    out << "  level " << level["level"].get<int>() << ": " << dims(level["dims"]) << " split voxels ("
        << megabytes(level["bytes"].get<double>()) << "), " << std::fixed << std::setprecision(2)
        << 100.0 * level["split_fraction"].get<double>() << " % split, " << megabytes(level["stored_bytes"].get<double>())
        << " stored, " << level["bricks"].get<size_t>() << " bricks (" << level["uniform_bricks"].get<size_t>()
        << " uniform)\n";
    out.unsetf(std::ios::fixed);
  }
  const json& octree = r["octree"];
  out << "  octree: " << megabytes(octree["stored_bytes"].get<double>()) << " stored, " << std::setprecision(3)
      << octree["compression_ratio"].get<double>() << " x smaller than the raw input\n";
  if (!r["baselines"].is_null())
  {
    for (const char* name : { "nearest", "linear" })
    {
      const json& b = r["baselines"][name];
      out << "  " << name << " pyramid: " << b["levels"].size() << " levels, "
          << megabytes(b["stored_bytes"].get<double>()) << " stored\n";
    }
  }
  if (r.contains("progress"))
  {
    out << "  INCOMPLETE: rerun the same conversion to resume\n";
  }
}

} // namespace svxtool
