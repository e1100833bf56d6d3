#include "ConvertVolume.h"

#include "Commands.h"
#include "MpiSession.h"
#include "Progress.h"
#include "StoreReport.h"
#include "VolumeFiles.h"

#include "svx/encoding/VolumeEncoding.h"
#include "svx/octree/VolumeSource.h"
#include "svx/resample/Reconstruction.h"
#include "svx/store/Store.h"
#include "svx/store/StorePieces.h"
#include "svx/store/WriteLock.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelScalarTypes.h"

#include <tbb/info.h>

#include <sys/resource.h>

#include <chrono>
#include <filesystem>

namespace svxtool
{

namespace
{
/// --force replaces whatever is at the output; otherwise the store writer decides (it resumes
/// or replaces stores, and refuses any other file).
void prepareOutput(const std::string& output, bool force)
{
  std::error_code ec;
  if (force && std::filesystem::is_regular_file(output, ec))
  {
    // Not from under another conversion writing it.
    const svx::WriteLock lock(output);
    svx::removeStoreFiles(output);
  }
  else if (force)
  {
    std::filesystem::remove(output, ec);
  }
}

/// The finest split level sampled at every input voxel, against the input.
nlohmann::json verify(vtkAlgorithm* source, const svx::VolumeSource& volume, const std::string& arrayName, int threads)
{
  source->UpdateWholeExtent();
  vtkImageData* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  vtkDataArray* input =
    arrayName.empty() ? image->GetPointData()->GetScalars() : image->GetPointData()->GetArray(arrayName.c_str());
  const svx::VolumeInfo& info = volume.info();
  std::vector<uint16_t> codes(static_cast<size_t>(input->GetNumberOfTuples()));
  vtkSplitVoxelScalarTypes::Dispatch(input->GetDataType(),
    [&](auto zero)
    {
      using T = decltype(zero);
      svx::encodeValues(static_cast<const T*>(input->GetVoidPointer(0)), codes.size(), info.codec, codes.data());
    });
  svx::TaskOptions options;
  options.threads = threads;
  const auto level = volume.splitLevel(volume.splitLevels().front());
  const svx::ReconstructionStats stats =
    svx::measureReconstruction(*level, { codes.data(), info.dims }, info.codec, options);
  return { { "agreement", stats.agreement() }, { "mean_abs_error", stats.meanAbsError },
    { "rms_error", stats.rmsError } };
}
} // namespace

nlohmann::json convertToStore(vtkAlgorithm* source, const std::string& output, const ConversionSettings& settings)
{
  // In pieces, each process replaces only its own piece.
  prepareOutput(settings.pieces > 1 ? svx::storePiecePath(output, settings.piece, settings.pieces) : output,
    settings.force);
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputConnection(source->GetOutputPort());
  if (!settings.arrayName.empty())
  {
    converter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, settings.arrayName.c_str());
  }
  converter->SetKind(settings.kind == "labels" ? vtkSplitVoxelConverter::LABELS : vtkSplitVoxelConverter::INTENSITY);
  converter->SetBlockSize(settings.fit.blockSize);
  converter->SetOverlap(settings.fit.overlap);
  converter->SetSeparationThreshold(settings.fit.separationThreshold);
  converter->SetIntensityThreshold(settings.fit.intensityThreshold);
  converter->SetMaxIterations(settings.fit.maxIterations);
  converter->SetFitStatistics(static_cast<int>(settings.fit.statistics));
  converter->SetSurfacePlanes(settings.surfacePlanes);
  if (!settings.labelValues.empty() && settings.kind != "labels")
  {
    throw CommandError{ "--labels lists the values of a label volume; this conversion is of intensities" };
  }
  converter->SetLabelValues(settings.labelValues);
  converter->SetCoarseFit(static_cast<int>(settings.fit.coarseFit));
  converter->SetIntensityValue(static_cast<int>(settings.fit.intensityValue));
  converter->SetPlanePlacement(static_cast<int>(settings.fit.planePlacement));
  converter->SetBrickSize(settings.brickSize);
  converter->SetBaselines(settings.baselines);
  converter->SetNumberOfThreads(settings.threads);
  converter->SetFileName(output.c_str());
  converter->SetInputDescription(settings.inputDescription.c_str());
  if (settings.progress)
  {
    showProgress(converter, "converting");
  }
  const bool inPieces = settings.pieces > 1;
  if (inPieces && (settings.piece < 0 || settings.piece >= settings.pieces))
  {
    throw CommandError{ "--piece must be from 0 to " + std::to_string(settings.pieces - 1) + ", got " +
      std::to_string(settings.piece) };
  }
  if (inPieces && settings.verify)
  {
    throw CommandError{ "--verify reads the whole input: verify the merged store instead (svx info --check)" };
  }
  const auto start = std::chrono::steady_clock::now();
  if (inPieces)
  {
    converter->UpdatePiece(settings.piece, settings.pieces, 0);
  }
  else
  {
    converter->Update();
  }
  // The most memory each process (each rank, under mpirun) held: gathered from every rank
  // whether its part went well or not, so that none waits for another.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const std::vector<double> peaks = MpiSession::gather(static_cast<double>(usage.ru_maxrss) / 1024.0);
  throwIfVtkFailed("cannot convert " + settings.inputName + " to " + output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A piece alone leaves its piece, unless the whole store was already there.
  const bool merged = !inPieces || MpiSession::ranks() == settings.pieces ||
    std::string(converter->GetLastOutcome()) == "up to date";
  vtkSplitVoxelImageData* result = converter->GetOutput();
  if (merged && (!result || !result->HasSplitVoxels()))
  {
    throw CommandError{ "conversion produced nothing" };
  }
  const std::string written = merged ? output : svx::storePiecePath(output, settings.piece, settings.pieces);
  const svx::StoreInfo stored = svx::readStoreInfo(written);
  nlohmann::json report = storeReport(written, stored);
  const svx::VolumeInfo& info = stored.volume;
  // A piece alone reads its share of the input.
  const double share = merged ? 1.0 : 1.0 / settings.pieces;
  const double inputBytes =
    share * static_cast<double>(svx::voxelCount(info.dims)) * svx::scalarTypeBytes(info.scalarType);
  nlohmann::json conversion = {
    { "outcome", converter->GetLastOutcome() },
    { "seconds", seconds },
    { "threads", settings.threads > 0 ? settings.threads : tbb::info::default_concurrency() },
    { "input_mb_per_s", inputBytes / 1e6 / seconds },
  };
  if (inPieces)
  {
    conversion["pieces"] = settings.pieces;
    const bool ranks = MpiSession::ranks() == settings.pieces;
    conversion[ranks ? "ranks" : "piece"] = ranks ? settings.pieces : settings.piece;
  }
  conversion["peak_rss_mib"] = peaks;
  if (settings.verify)
  {
    conversion.update(verify(source, *result->GetVolumeSource(), settings.arrayName, settings.threads));
  }
  report["conversion"] = conversion;
  return report;
}

} // namespace svxtool
