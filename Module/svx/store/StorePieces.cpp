#include "StorePieces.h"

#include "Store.h"
#include "StoreWriter.h"
#include "VolumeInfoJson.h"
#include "WriteLock.h"
#include "../octree/OctreeBuilder.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace svx
{

namespace
{
std::string pieceSuffix(int piece, int pieces)
{
  return " (piece " + std::to_string(piece) + " of " + std::to_string(pieces) + ")";
}

std::string pieceName(int piece, int pieces)
{
  return "piece " + std::to_string(piece) + " of " + std::to_string(pieces);
}
} // namespace

std::string storePiecePath(const std::string& store, int piece, int pieces)
{
  return store + ".piece-" + std::to_string(piece) + "-of-" + std::to_string(pieces);
}

std::pair<int, int> pieceSlabs(int slabCount, int piece, int pieces)
{
  const auto at = [&](int i) { return static_cast<int>(static_cast<long long>(slabCount) * i / pieces); };
  return { at(piece), at(piece + 1) };
}

std::string pieceInput(const std::string& input, int piece, int pieces)
{
  return input + pieceSuffix(piece, pieces);
}

std::string mergeStorePieces(const std::string& store, int pieces, const TaskOptions& options)
{
  if (pieces < 1)
  {
    throw StoreError("a store is merged from at least one piece, not " + std::to_string(pieces));
  }
  // Every piece, complete and of one build, before anything is written.
  std::vector<StoreInfo> infos;
  std::vector<std::unique_ptr<WriteLock>> locks; // no piece is still being written
  std::string input;
  for (int i = 0; i < pieces; ++i)
  {
    const std::string path = storePiecePath(store, i, pieces);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
    {
      if (i == 0 && std::filesystem::is_regular_file(store, ec))
      {
        // Merged and removed by an earlier run: nothing to do when that run finished.
        const StoreInfo done = readStoreInfo(store);
        if (done.complete)
        {
          return "up to date";
        }
      }
      throw StoreError(path + ": " + pieceName(i, pieces) + " of " + store + " is missing: convert it first");
    }
    locks.push_back(std::make_unique<WriteLock>(path));
    StoreInfo info = readStoreInfo(path);
    const std::string suffix = pieceSuffix(i, pieces);
    const bool named = info.input.size() > suffix.size() &&
      info.input.compare(info.input.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (!named)
    {
      throw StoreError(path + " is not " + pieceName(i, pieces) + " of a conversion (its input: " + info.input + ")");
    }
    const std::string pieceOf = info.input.substr(0, info.input.size() - suffix.size());
    if (i == 0)
    {
      input = pieceOf;
    }
    else if (pieceOf != input || volumeInfoToJson(info.volume) != volumeInfoToJson(infos[0].volume) ||
      info.brickSize != infos[0].brickSize || info.baselines != infos[0].baselines)
    {
      throw StoreError(path + " is not of the same conversion as " + storePiecePath(store, 0, pieces) +
        " (its input, settings or codec differ)");
    }
    infos.push_back(std::move(info));
  }
  const StoreInfo& first = infos[0];
  const VolumeInfo& volume = first.volume;
  const std::vector<LevelShape> shapes =
    octreeLevels(volume.dims, volume.fit.blockSize, first.brickSize, first.baselines, false);
  const int firstLevel = levelOfBlockSize(volume.fit.blockSize);
  const int slabCount = (levelDims(volume.dims, firstLevel).z + first.brickSize - 1) / first.brickSize;
  for (int i = 0; i < pieces; ++i)
  {
    const int done = infos[static_cast<size_t>(i)].progress.rows(firstLevel);
    const auto [begin, end] = pieceSlabs(slabCount, i, pieces);
    if (begin < end && done < end)
    {
      throw StoreError(storePiecePath(store, i, pieces) + ": " + pieceName(i, pieces) + " is unfinished (" +
        std::to_string(std::max(0, done - begin)) + " of its " + std::to_string(end - begin) +
        " slabs): convert it again to resume it");
    }
  }

  std::string outcome = "merged";
  {
    StoreWriter writer(store, volume, volume.kind(), first.brickSize, first.baselines, input, options);
    if (writer.state() == StoreWriter::State::UpToDate)
    {
      outcome = "up to date";
    }
    else
    {
      if (writer.state() == StoreWriter::State::New)
      {
        writer.create(volume, shapes);
      }
      else
      {
        outcome = "resumed";
      }
      int done = writer.progress().rows(firstLevel);
      for (int i = 0; i < pieces; ++i)
      {
        const auto [begin, end] = pieceSlabs(slabCount, i, pieces);
        if (end <= done || begin == end)
        {
          continue;
        }
        if (begin != done)
        {
          throw StoreError(store + ": an earlier merge left " + std::to_string(done) + " slabs, not a piece's end");
        }
        writer.takePiece(storePiecePath(store, i, pieces), infos[static_cast<size_t>(i)].progress);
        done = end;
      }
      OctreeBuilder builder(volume, first.brickSize, first.baselines, writer, options);
      builder.buildCoarserLevels();
    }
  }
  locks.clear();
  for (int i = 0; i < pieces; ++i)
  {
    removeStoreFiles(storePiecePath(store, i, pieces));
  }
  return outcome;
}

} // namespace svx
