#include "ConvertVolume.h"

#include "Commands.h"
#include "Progress.h"
#include "StoreReport.h"
#include "VolumeFiles.h"

#include "svx/Store.h"
#include "svx/VolumeEncoding.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSplitVoxelConverter.h"
#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelScalarTypes.h"

#include <tbb/info.h>

#include <chrono>
#include <filesystem>

namespace svxtool
{

namespace
{
vtkDataArray* scalarsToConvert(vtkImageData* image, const std::string& arrayName)
{
  vtkPointData* points = image->GetPointData();
  vtkDataArray* array = arrayName.empty() ? points->GetScalars() : points->GetArray(arrayName.c_str());
  if (!array)
  {
    throw CommandError{ arrayName.empty() ? std::string("the volume has no point scalars")
                                          : "the volume has no point array named '" + arrayName + "'" };
  }
  return array;
}

void checkOutputPath(const std::string& output, bool force)
{
  std::error_code ec;
  if (std::filesystem::exists(output, ec) && !svx::looksLikeSqlite(output) && !force)
  {
    throw CommandError{ output + " exists and is not a split-voxel store; not overwriting it (use --force)" };
  }
}

svx::ReconstructionStats verify(vtkDataArray* input, const svx::SplitVoxelVolume& volume, int threads)
{
  std::vector<uint16_t> codes(static_cast<size_t>(input->GetNumberOfTuples()));
  vtkSplitVoxelScalarTypes::Dispatch(input->GetDataType(),
    [&](auto zero)
    {
      using T = decltype(zero);
      svx::encodeValues(static_cast<const T*>(input->GetVoidPointer(0)), codes.size(), volume.info.codec, codes.data());
    });
  svx::TaskOptions options;
  options.threads = threads;
  return svx::measureReconstruction(volume.levels[0], { codes.data(), volume.info.dims }, volume.info.codec, options);
}
} // namespace

nlohmann::json convertToStore(vtkImageData* image, const std::string& output, const ConversionSettings& settings)
{
  checkOutputPath(output, settings.force);
  vtkDataArray* scalars = scalarsToConvert(image, settings.arrayName);
  vtkNew<vtkSplitVoxelConverter> converter;
  converter->SetInputData(image);
  converter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scalars->GetName());
  converter->SetKind(settings.kind == "labels" ? vtkSplitVoxelConverter::LABELS : vtkSplitVoxelConverter::INTENSITY);
  converter->SetBlockSize(settings.fit.blockSize);
  converter->SetOverlap(settings.fit.overlap);
  converter->SetSeparationThreshold(settings.fit.separationThreshold);
  converter->SetIntensityThreshold(settings.fit.intensityThreshold);
  converter->SetMaxIterations(settings.fit.maxIterations);
  converter->SetNumberOfThreads(settings.threads);
  if (settings.progress)
  {
    showProgress(converter, "converting");
  }
  const auto start = std::chrono::steady_clock::now();
  converter->Update();
  throwIfVtkFailed("conversion failed");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkSplitVoxelImageData* result = converter->GetOutput();
  if (!result || !result->HasSplitVoxels())
  {
    throw CommandError{ "conversion produced nothing" };
  }
  const svx::SplitVoxelVolume& volume = *result->GetSplitVoxelVolume();
  svx::TaskOptions storeOptions;
  storeOptions.threads = settings.threads;
  svx::writeStore(output, volume, settings.brickSize, storeOptions);

  nlohmann::json report = storeReport(output, svx::readStoreInfo(output));
  const double inputBytes = static_cast<double>(scalars->GetNumberOfTuples()) * scalars->GetDataTypeSize();
  nlohmann::json conversion = {
    { "seconds", seconds },
    { "threads", settings.threads > 0 ? settings.threads : tbb::info::default_concurrency() },
    { "input_mb_per_s", inputBytes / 1e6 / seconds },
  };
  if (settings.verify)
  {
    const svx::ReconstructionStats stats = verify(scalars, volume, settings.threads);
    conversion["agreement"] = stats.agreement();
    conversion["mean_abs_error"] = stats.meanAbsError;
    conversion["rms_error"] = stats.rmsError;
  }
  report["conversion"] = conversion;
  return report;
}

} // namespace svxtool
