#include "vtkSplitVoxelConverter.h"

#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelPipeline.h"
#include "vtkSplitVoxelRanks.h"
#include "vtkSplitVoxelScalarTypes.h"

#include "svx/encoding/VolumeEncoding.h"
#include "svx/octree/MemoryLevels.h"
#include "svx/octree/OctreeBuilder.h"
#include "svx/octree/VolumeSource.h"
#include "svx/store/StorePieces.h"
#include "svx/store/StoreWriter.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <optional>
#include <set>

vtkStandardNewMacro(vtkSplitVoxelConverter);

namespace
{
/// The scan of the input (labels, or the range of wide intensities) is a small share of the work.
constexpr double ScanShare = 0.05;
} // namespace

/// One conversion, carried across the streamed updates of its slabs.
struct vtkSplitVoxelConverter::Run
{
  enum class Phase
  {
    Scan,
    Build,
    Done
  };
  Phase phase = Phase::Scan;
  int slab = 0;
  int wholeExtent[6];
  svx::VolumeInfo info;
  svx::VolumeKind kind = svx::VolumeKind::Intensity;
  bool typeKnown = false;
  std::string outcome = "converted";
  // Scan results.
  std::set<double> labels;
  double lowest = 0.0;
  double highest = 0.0;
  bool sawValues = false;
  // The build.
  svx::TaskOptions options;
  std::unique_ptr<svx::StoreWriter> store;
  std::unique_ptr<svx::MemoryLevels> memory;
  std::unique_ptr<svx::OctreeBuilder> builder;
  /// False for an upstream that cannot be asked for sub-extents: it is read whole, once.
  bool streamInput = true;

  int slabThickness = 1; ///< input slices per scan slab: those of one brick row

  // A conversion in pieces (svx/store/StorePieces.h): this process builds piece `piece` of
  // `pieces` beside the store; with `ranks`, every piece at once, merged on rank 0.
  int piece = 0;
  int pieces = 1;
  vtkMultiProcessController* ranks = nullptr;
  bool ranksStopped = false; ///< an agreement failed: the ranks exchange nothing more
  bool storeComplete = false; ///< in pieces: the store they make was already there
  std::optional<svx::ValueCodec> resumedCodec; ///< a resumed piece's, which the ranks' scan must give again
  int scanEnd = 0;           ///< the scan's slabs: [0, scanEnd), or the rank's own

  bool inPieces() const { return pieces > 1; }
  int scanSlabs() const { return (info.dims.z + slabThickness - 1) / slabThickness; }
  /// Input slices [z0, z1) (volume indices) the current step needs.
  std::pair<int, int> slices() const
  {
    if (phase == Phase::Scan && slab < scanEnd)
    {
      return { slab * slabThickness, std::min(info.dims.z, (slab + 1) * slabThickness) };
    }
    if (phase == Phase::Build && slab < builder->slabEnd())
    {
      return builder->slabInput(slab);
    }
    return { 0, 1 }; // nothing more to read: one slice keeps the pipeline going
  }
  bool needsInput() const
  {
    return (phase == Phase::Scan && slab < scanEnd) || (phase == Phase::Build && slab < builder->slabEnd());
  }
  /// With ranks: whether every rank's part went well (false stops every rank here).
  bool agree(bool ok)
  {
    if (!ranks || ranksStopped)
    {
      return ok;
    }
    ranksStopped = !vtkSplitVoxelRanks::Agree(ranks, ok);
    return !ranksStopped;
  }
};

vtkSplitVoxelConverter::vtkSplitVoxelConverter()
{
  const svx::FitParameters defaults;
  this->BlockSize = defaults.blockSize;
  this->Overlap = defaults.overlap;
  this->SeparationThreshold = defaults.separationThreshold;
  this->IntensityThreshold = defaults.intensityThreshold;
  this->MaxIterations = defaults.maxIterations;
  this->FitStatistics = static_cast<int>(defaults.statistics);
  this->CoarseFit = static_cast<int>(defaults.coarseFit);
  this->IntensityValue = static_cast<int>(defaults.intensityValue);
  this->PlanePlacement = static_cast<int>(defaults.planePlacement);
  this->BrickSize = svx::DefaultBrickSize;
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkSplitVoxelConverter::~vtkSplitVoxelConverter() = default;

vtkSplitVoxelImageData* vtkSplitVoxelConverter::GetOutput()
{
  return vtkSplitVoxelImageData::SafeDownCast(this->GetOutputDataObject(0));
}

void vtkSplitVoxelConverter::SetLabelValues(const std::vector<double>& values)
{
  if (values != this->LabelValues)
  {
    this->LabelValues = values;
    this->Modified();
  }
}

void vtkSplitVoxelConverter::SetSurfacePlanes(std::shared_ptr<const svx::SurfacePlanes> planes)
{
  if (planes != this->SurfacePlanes)
  {
    this->SurfacePlanes = std::move(planes);
    this->Modified();
  }
}

vtkTypeBool vtkSplitVoxelConverter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // vtkImageAlgorithm leaves data-object creation to the executive, which cannot make our class.
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkSplitVoxelConverter::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!vtkSplitVoxelImageData::GetData(outInfo))
  {
    vtkNew<vtkSplitVoxelImageData> output;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  return 1;
}

int vtkSplitVoxelConverter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output starts at index 0: its origin is the input's first voxel.
  vtkSplitVoxelPipeline::SetSampledGeometry(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0), 1);
  // Asked for a piece, a conversion into a store converts it with the other ranks and gives
  // the piece of the store (StartRun); the executive must not cut an extent of its own.
  if (!this->FileName.empty())
  {
    outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  }
  return 1;
}

void vtkSplitVoxelConverter::StartRun(vtkInformation* inInfo, int piece, int pieces)
{
  auto run = std::make_unique<Run>();
  if (pieces > 1 && !this->FileName.empty())
  {
    run->piece = piece;
    run->pieces = pieces;
    run->ranks = vtkSplitVoxelRanks::ForPieces(piece, pieces);
  }
  try
  {
    this->StartRun(inInfo, *run);
  }
  catch (...)
  {
    run->agree(false);
    throw;
  }
  this->Current = std::move(run);
  if (this->Current->phase == Run::Phase::Scan)
  {
    // 8- and 16-bit intensities map to codes by their type alone, and labels given map to
    // theirs: no scan is needed.
    const bool byType = this->Current->kind == svx::VolumeKind::Intensity && this->Current->typeKnown &&
      svx::scalarTypeBytes(this->Current->info.scalarType) <= 2;
    const bool givenLabels = this->Current->kind == svx::VolumeKind::Labels && !this->LabelValues.empty();
    if (byType || givenLabels)
    {
      Run& run = *this->Current;
      run.info.codec = byType ? svx::ValueCodec::forIntensity(run.info.scalarType, 0.0, 0.0)
                              : svx::ValueCodec::forLabels(this->LabelValues);
      if (run.resumedCodec && !(*run.resumedCodec == run.info.codec))
      {
        throw std::invalid_argument("the labels given differ from those piece " + std::to_string(run.piece) +
          " was begun with: give the same, or convert again with --force (Force) to start over");
      }
      this->StartBuild();
    }
  }
  else if (this->Current->phase == Run::Phase::Build)
  {
    this->StartBuild();
  }
}

void vtkSplitVoxelConverter::StartRun(vtkInformation* inInfo, Run& run)
{
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), run.wholeExtent);
  const int* e = run.wholeExtent;
  run.info.dims = svx::Dims(e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1);
  if (glm::any(glm::lessThan(run.info.dims, svx::Dims(1))))
  {
    throw std::invalid_argument("the input image is empty");
  }
  double spacing[3] = { 1, 1, 1 };
  double origin[3] = { 0, 0, 0 };
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  run.info.spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
  run.info.origin = glm::dvec3(origin[0], origin[1], origin[2]) + glm::dvec3(e[0], e[2], e[4]) * run.info.spacing;
  run.info.fit.blockSize = this->BlockSize;
  run.info.fit.overlap = this->Overlap;
  run.info.fit.separationThreshold = this->SeparationThreshold;
  run.info.fit.intensityThreshold = this->IntensityThreshold;
  run.info.fit.maxIterations = this->MaxIterations;
  run.info.fit.statistics = static_cast<svx::FitStatistics>(this->FitStatistics);
  if (svx::levelOfBlockSize(this->BlockSize) < 0)
  {
    throw std::invalid_argument(
      "the block size must be a power of two (1, 2, 4, ...), got " + std::to_string(this->BlockSize));
  }
  run.kind = this->Kind == LABELS ? svx::VolumeKind::Labels : svx::VolumeKind::Intensity;
  run.info.fit.coarseFit = static_cast<svx::CoarseFit>(this->CoarseFit);
  run.info.fit.intensityValue = static_cast<svx::IntensityValue>(this->IntensityValue);
  run.info.fit.planePlacement = static_cast<svx::PlanePlacement>(this->PlanePlacement);
  run.info.fit = run.info.fit.forKind(run.kind);
  // VTK 9.2's vtkMetaImageReader writes past its output when asked for a sub-extent.
  vtkAlgorithm* upstream = this->GetInputAlgorithm();
  run.streamInput = !(upstream && upstream->IsA("vtkMetaImageReader"));
  run.slabThickness = this->BrickSize * this->BlockSize;
  run.options.threads = this->NumberOfThreads;

  // The scalars' name and type, when the input's information tells them (readers do): the
  // chosen array's, else the active scalars'.
  const auto setType = [&](int vtkType)
  {
    vtkSplitVoxelScalarTypes::Dispatch(vtkType,
      [&](auto zero)
      {
        run.info.scalarType = svx::scalarTypeOf<decltype(zero)>();
        run.typeKnown = true;
      });
  };
  vtkInformation* chosen = this->GetInputArrayInformation(0);
  // ParaView names no array (an empty name) until one is chosen: then the active scalars.
  const char* chosenName = chosen && chosen->Has(vtkDataObject::FIELD_NAME()) &&
      chosen->Get(vtkDataObject::FIELD_NAME())[0] != '\0'
    ? chosen->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  vtkInformation* field = chosenName
    ? vtkDataObject::GetNamedFieldInformation(inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, chosenName)
    : vtkDataObject::GetActiveFieldInformation(
        inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  if (chosenName)
  {
    run.info.scalarsName = chosenName;
  }
  else if (field && field->Has(vtkDataObject::FIELD_NAME()))
  {
    run.info.scalarsName = field->Get(vtkDataObject::FIELD_NAME());
  }
  if (field && field->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
  {
    setType(field->Get(vtkDataObject::FIELD_ARRAY_TYPE()));
  }
  // An image given with SetInputData names its arrays itself, and holds the chosen array, whose
  // type the pipeline information may not tell.
  if (auto* data = vtkImageData::SafeDownCast(inInfo->Get(vtkDataObject::DATA_OBJECT())))
  {
    vtkDataArray* scalars = data->GetPointData()->GetScalars();
    if (!chosenName && scalars && scalars->GetName())
    {
      run.info.scalarsName = scalars->GetName();
    }
    if (vtkDataArray* named = chosenName ? data->GetPointData()->GetArray(chosenName) : nullptr)
    {
      setType(named->GetDataType());
    }
  }
  run.scanEnd = run.scanSlabs();
  if (run.ranks)
  {
    // Each rank scans its own slabs; the ranks then agree on the codec (FinishScan).
    run.slab = svx::pieceSlabs(run.scanSlabs(), run.piece, run.pieces).first;
    run.scanEnd = svx::pieceSlabs(run.scanSlabs(), run.piece, run.pieces).second;
  }
  if (this->FileName.empty())
  {
    return;
  }
  if (run.inPieces() &&
    svx::isStoreUpToDate(this->FileName, run.info, run.kind, this->BrickSize, this->Baselines,
      this->InputDescription))
  {
    run.phase = Run::Phase::Done;
    run.outcome = "up to date";
    run.storeComplete = true;
    return;
  }
  const std::string path = run.inPieces() ? svx::storePiecePath(this->FileName, run.piece, run.pieces)
                                           : this->FileName;
  const std::string input =
    run.inPieces() ? svx::pieceInput(this->InputDescription, run.piece, run.pieces) : this->InputDescription;
  run.store = std::make_unique<svx::StoreWriter>(
    path, run.info, run.kind, this->BrickSize, this->Baselines, input, run.options);
  if (run.store->state() == svx::StoreWriter::State::UpToDate)
  {
    run.phase = Run::Phase::Done;
    run.outcome = "up to date";
  }
  else if (run.store->state() == svx::StoreWriter::State::Resumable)
  {
    run.info = run.store->resumedInfo();
    run.typeKnown = true;
    run.outcome = "resumed";
    if (run.ranks)
    {
      // The ranks agree on the codec together, whether their pieces are new or resumed.
      run.resumedCodec = run.info.codec;
    }
    else
    {
      run.phase = Run::Phase::Build;
    }
  }
}

void vtkSplitVoxelConverter::StartBuild()
{
  Run& run = *this->Current;
  run.phase = Run::Phase::Build;
  const bool inputLevel = this->KeepInputLevel && !run.store && run.kind != svx::VolumeKind::Labels;
  const std::vector<svx::LevelShape> shapes =
    svx::octreeLevels(run.info.dims, run.info.fit.blockSize, this->BrickSize, this->Baselines, inputLevel);
  svx::LevelSink* sink = nullptr;
  if (run.store)
  {
    if (run.store->state() == svx::StoreWriter::State::New)
    {
      run.store->create(run.info, shapes);
    }
    sink = run.store.get();
  }
  else
  {
    run.memory = std::make_unique<svx::MemoryLevels>(run.info, this->BrickSize, shapes);
    sink = run.memory.get();
  }
  const double begin = run.sawValues ? ScanShare : 0.0;
  svx::TaskOptions options = run.options;
  options.progress = [this, begin](double fraction)
  {
    this->UpdateProgress(begin + (1.0 - begin) * fraction);
    return !this->GetAbortExecute();
  };
  run.builder =
    std::make_unique<svx::OctreeBuilder>(run.info, this->BrickSize, this->Baselines, *sink, options, inputLevel);
  run.builder->setSurfacePlanes(this->SurfacePlanes);
  if (run.inPieces())
  {
    run.builder->setPiece(run.piece, run.pieces);
  }
  run.slab = run.builder->firstPendingSlab();
}

int vtkSplitVoxelConverter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  try
  {
    if (!this->Current)
    {
      const auto [piece, pieces] = vtkSplitVoxelPipeline::RequestedPiece(outputVector->GetInformationObject(0));
      this->StartRun(inInfo, piece, pieces);
    }
  }
  catch (const std::exception& e)
  {
    if (this->Current)
    {
      this->Current->agree(false);
    }
    this->Current.reset();
    vtkErrorMacro("cannot start the conversion: " << e.what());
    return 0;
  }
  const auto [z0, z1] = this->Current->slices();
  int extent[6];
  std::copy(this->Current->wholeExtent, this->Current->wholeExtent + 6, extent);
  if (this->Current->streamInput)
  {
    extent[4] = this->Current->wholeExtent[4] + z0;
    extent[5] = this->Current->wholeExtent[4] + z1 - 1;
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  // Exactly these slices, also when this output was asked for a piece: the piece number would
  // have the executive cut the extent again.
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  return 1;
}

void vtkSplitVoxelConverter::ProcessSlab(vtkImageData* input, vtkDataArray* scalars)
{
  Run& run = *this->Current;
  const auto [z0, z1] = run.slices();
  const int* e = input->GetExtent();
  const int* w = run.wholeExtent;
  if (e[0] > w[0] || e[1] < w[1] || e[2] > w[2] || e[3] < w[3] || e[4] > w[4] + z0 || e[5] < w[4] + z1 - 1)
  {
    throw std::runtime_error("the input did not provide the slab it was asked for");
  }
  const svx::Dims inDims(e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1);
  if (inDims.x != run.info.dims.x || inDims.y != run.info.dims.y)
  {
    throw std::runtime_error("the input's x and y extent changed during the conversion");
  }
  const size_t slice = static_cast<size_t>(inDims.x) * static_cast<size_t>(inDims.y);
  const size_t first = slice * static_cast<size_t>(w[4] + z0 - e[4]);
  const size_t count = slice * static_cast<size_t>(z1 - z0);
  const bool supported = vtkSplitVoxelScalarTypes::Dispatch(scalars->GetDataType(),
    [&](auto zero)
    {
      using T = decltype(zero);
      const T* values = static_cast<const T*>(scalars->GetVoidPointer(0)) + first;
      const svx::ScalarType type = svx::scalarTypeOf<T>();
      if (run.typeKnown && type != run.info.scalarType)
      {
        throw std::runtime_error(std::string("the input's scalar type changed from ") +
          svx::scalarTypeName(run.info.scalarType) + " to " + svx::scalarTypeName(type));
      }
      run.info.scalarType = type;
      run.typeKnown = true;
      if (run.phase == Run::Phase::Scan)
      {
        svx::detail::checkFinite(values, count, run.info.dims.x, run.info.dims.y, z0);
        if (run.kind == svx::VolumeKind::Labels)
        {
          for (double v : svx::detail::distinctValues(values, count))
          {
            run.labels.insert(v);
          }
          if (run.labels.size() > 65536)
          {
            throw std::invalid_argument("a label volume may hold at most 65536 distinct labels");
          }
        }
        else
        {
          const auto [lo, hi] = std::minmax_element(values, values + count);
          run.lowest = run.sawValues ? std::min(run.lowest, static_cast<double>(*lo)) : *lo;
          run.highest = run.sawValues ? std::max(run.highest, static_cast<double>(*hi)) : *hi;
        }
        run.sawValues = true;
        return;
      }
      std::vector<uint16_t> codes(count);
      svx::encodeValues(values, count, run.info.codec, codes.data());
      run.builder->addSlab(run.slab, svx::SlabView<uint16_t>(codes.data(), run.info.dims, z0, z1));
    });
  if (!supported)
  {
    throw std::invalid_argument(std::string("scalar type ") + scalars->GetDataTypeAsString() +
      " is not supported (use 8-, 16- or 32-bit integers, float or double)");
  }
  ++run.slab;
  if (run.phase == Run::Phase::Scan)
  {
    this->UpdateProgress(ScanShare * run.slab / run.scanEnd);
    if (this->GetAbortExecute())
    {
      throw svx::Cancelled();
    }
  }
}

void vtkSplitVoxelConverter::FinishScan()
{
  Run& run = *this->Current;
  if (run.ranks)
  {
    if (!run.agree(true))
    {
      throw std::runtime_error("another rank's conversion failed (its log says why)");
    }
    if (run.kind == svx::VolumeKind::Labels)
    {
      vtkSplitVoxelRanks::CombineLabels(run.ranks, run.labels);
    }
    else
    {
      vtkSplitVoxelRanks::CombineRange(run.ranks, run.sawValues, run.lowest, run.highest);
    }
    // A rank whose piece holds no slab learns the scalar type from the information alone.
  }
  if (run.labels.size() > 65536)
  {
    throw std::invalid_argument("a label volume may hold at most 65536 distinct labels");
  }
  run.info.codec = run.kind == svx::VolumeKind::Labels
    ? svx::ValueCodec::forLabels(std::vector<double>(run.labels.begin(), run.labels.end()))
    : svx::ValueCodec::forIntensity(run.info.scalarType, run.lowest, run.highest);
  if (run.resumedCodec && !(*run.resumedCodec == run.info.codec))
  {
    throw std::runtime_error("the input's values changed since piece " + std::to_string(run.piece) +
      " was begun: convert again with --force (Force) to start over");
  }
  this->StartBuild();
}

void vtkSplitVoxelConverter::FinishBuild()
{
  Run& run = *this->Current;
  if (!run.inPieces())
  {
    run.builder->buildCoarserLevels();
    run.phase = Run::Phase::Done;
    return;
  }
  const std::string failed = "another rank's conversion failed (its log says why)";
  if (run.ranks)
  {
    // Every piece has its slabs: each makes its rows of the coarser levels, level by level,
    // from the level below that every piece has made.
    if (!run.agree(true))
    {
      throw std::runtime_error(failed);
    }
    svx::StorePiecesReader finer(this->FileName, run.pieces);
    for (int level = run.builder->firstLevel() + 1; level <= run.builder->lastPieceLevel(); ++level)
    {
      run.builder->buildPieceLevel(level, finer);
      if (!run.agree(true))
      {
        throw std::runtime_error(failed);
      }
    }
  }
  // The piece is complete: released, for the merge to take.
  run.builder.reset();
  run.store.reset();
  if (!run.ranks)
  {
    run.phase = Run::Phase::Done;
    return;
  }
  if (!run.agree(true))
  {
    throw std::runtime_error(failed);
  }
  std::string problem;
  if (run.piece == 0)
  {
    svx::TaskOptions options = run.options;
    options.progress = [this](double fraction)
    {
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute();
    };
    try
    {
      svx::mergeStorePieces(this->FileName, run.pieces, options);
    }
    catch (const std::exception& e)
    {
      problem = e.what();
    }
  }
  if (!run.agree(problem.empty()))
  {
    throw std::runtime_error(problem.empty() ? "the merge on rank 0 failed (its log says why)" : problem);
  }
  run.phase = Run::Phase::Done;
}

void vtkSplitVoxelConverter::Finish(vtkSplitVoxelImageData* output)
{
  Run& run = *this->Current;
  std::shared_ptr<const svx::VolumeSource> source;
  if (run.memory)
  {
    source = svx::memorySource(std::make_shared<const svx::SplitVoxelVolume>(run.memory->release()));
  }
  else if (run.inPieces() && !run.ranks && !run.storeComplete)
  {
    // A piece alone: no store to show until the pieces are merged.
    output->Initialize();
    this->LastOutcome = run.outcome;
    return;
  }
  else
  {
    run.store.reset();
    source = svx::storeSource(this->FileName);
  }
  output->SetVolumeSource(source);
  if (run.ranks)
  {
    output->SetPieceOfVolume(run.piece, run.pieces);
  }
  this->LastOutcome = run.outcome;
}

int vtkSplitVoxelConverter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkSplitVoxelImageData* output = vtkSplitVoxelImageData::GetData(outputVector);
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  if (!this->Current)
  {
    return 0; // RequestUpdateExtent failed and said why
  }
  if (!input || !output)
  {
    vtkErrorMacro("the input must be a vtkImageData");
    this->Current.reset();
    return 0;
  }
  try
  {
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
    if (!scalars)
    {
      // No array chosen (ParaView leaves the name empty before its input has run).
      scalars = input->GetPointData()->GetScalars();
    }
    if (this->Current->needsInput())
    {
      if (!scalars)
      {
        throw std::invalid_argument("the input has no point scalars to convert (set them active, or choose an "
                                    "array with SetInputArrayToProcess)");
      }
      if (scalars->GetNumberOfComponents() != 1)
      {
        throw std::invalid_argument("array '" + std::string(scalars->GetName() ? scalars->GetName() : "") + "' has " +
          std::to_string(scalars->GetNumberOfComponents()) + " components; split voxels take one");
      }
      if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
      {
        throw std::invalid_argument("the scalars do not have one value per point");
      }
      if (this->Current->slab == 0 && input->GetDirectionMatrix() && !input->GetDirectionMatrix()->IsIdentity())
      {
        vtkWarningMacro("the input's direction matrix is ignored: the output is axis-aligned");
      }
      this->ProcessSlab(input, scalars);
    }
    if (this->Current->phase == Run::Phase::Scan && !this->Current->needsInput())
    {
      this->FinishScan();
    }
    if (this->Current->phase == Run::Phase::Build && !this->Current->needsInput())
    {
      this->FinishBuild();
    }
    if (this->Current->phase != Run::Phase::Done)
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
    this->Finish(output);
  }
  catch (const svx::Cancelled&)
  {
    this->Current->agree(false);
    output->Initialize();
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("conversion failed: " << e.what());
    this->Current->agree(false);
    output->Initialize();
    this->Current.reset();
    return 0;
  }
  this->Current.reset();
  return 1;
}

void vtkSplitVoxelConverter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kind: " << (this->Kind == LABELS ? "labels" : "intensity") << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "Overlap: " << this->Overlap << "\n";
  os << indent << "SeparationThreshold: " << this->SeparationThreshold << "\n";
  os << indent << "IntensityThreshold: " << this->IntensityThreshold << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "FitStatistics: " << svx::fitStatisticsName(static_cast<svx::FitStatistics>(this->FitStatistics))
     << "\n";
  os << indent << "CoarseFit: " << svx::coarseFitName(static_cast<svx::CoarseFit>(this->CoarseFit)) << "\n";
  os << indent << "IntensityValue: " << svx::intensityValueName(static_cast<svx::IntensityValue>(this->IntensityValue))
     << "\n";
  os << indent << "PlanePlacement: " << svx::planePlacementName(static_cast<svx::PlanePlacement>(this->PlanePlacement))
     << "\n";
  os << indent << "BrickSize: " << this->BrickSize << "\n";
  os << indent << "Baselines: " << this->Baselines << "\n";
  os << indent << "KeepInputLevel: " << this->KeepInputLevel << "\n";
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "InputDescription: " << this->InputDescription << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
