#include "StorePieces.h"

#include "Store.h"
#include "StoreSchema.h"
#include "StoreWriter.h"
#include "VolumeInfoJson.h"
#include "WriteLock.h"
#include "../octree/OctreeBuilder.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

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

std::string pieceInput(const std::string& input, int piece, int pieces)
{
  return input + pieceSuffix(piece, pieces);
}

StorePiecesReader::StorePiecesReader(const std::string& store, int pieces)
{
  for (int i = 0; i < pieces; ++i)
  {
    const std::string path = storePiecePath(store, i, pieces);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
    {
      throw StoreError(path + ": " + pieceName(i, pieces) + " of " + store + " is missing");
    }
    Pieces.push_back(std::make_unique<SqliteDatabase>(path, SqliteDatabase::Mode::ReadOnly));
  }
  Info = store::readInfo(*Pieces.front());
}

StorePiecesReader::~StorePiecesReader() = default;

std::vector<StorePiecesReader::Part> StorePiecesReader::parts(int level, int zBegin, int zEnd) const
{
  const int rows = static_cast<int>(Pieces.size());
  const int cells = levelDims(Info.volume.dims, level).z;
  const int brickRows = (cells + Info.brickSize - 1) / Info.brickSize;
  std::vector<Part> found;
  for (int i = 0; i < rows; ++i)
  {
    const auto [first, last] = pieceSlabs(brickRows, i, rows);
    const int z0 = std::max(zBegin, first * Info.brickSize);
    const int z1 = std::min(zEnd, std::min(cells, last * Info.brickSize));
    if (z0 < z1)
    {
      found.push_back({ static_cast<size_t>(i), z0, z1 });
    }
  }
  return found;
}

std::vector<SplitVoxel> StorePiecesReader::readSplit(int level, int zBegin, int zEnd)
{
  std::vector<SplitVoxel> cells;
  for (const Part& p : parts(level, zBegin, zEnd))
  {
    const std::vector<SplitVoxel> more = store::readSplitCells(*Pieces[p.piece], Info, level, p.zBegin, p.zEnd);
    cells.insert(cells.end(), more.begin(), more.end());
  }
  return cells;
}

std::vector<uint16_t> StorePiecesReader::readValues(Representation representation, int level, int zBegin, int zEnd)
{
  std::vector<uint16_t> cells;
  for (const Part& p : parts(level, zBegin, zEnd))
  {
    const std::vector<uint16_t> more =
      store::readValueCells(*Pieces[p.piece], Info, representation, level, p.zBegin, p.zEnd);
    cells.insert(cells.end(), more.begin(), more.end());
  }
  return cells;
}

std::vector<PackedLabelRow> StorePiecesReader::readStatistics(int level, int zBegin, int zEnd)
{
  std::vector<PackedLabelRow> rows;
  for (const Part& p : parts(level, zBegin, zEnd))
  {
    std::vector<PackedLabelRow> more = store::readLabelStatistics(*Pieces[p.piece], level, p.zBegin, p.zEnd);
    rows.insert(rows.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  return rows;
}

void StorePiecesReader::commit(const std::vector<LevelRows>&, const std::vector<PackedLabelRow>&, const BuildProgress&)
{
  throw std::logic_error("the pieces' reader does not write");
}

void StorePiecesReader::dropStatistics(int)
{
  throw std::logic_error("the pieces' reader does not write");
}

void StorePiecesReader::finish()
{
  throw std::logic_error("the pieces' reader does not write");
}

bool isStoreUpToDate(const std::string& store, const VolumeInfo& info, VolumeKind kind, int brickSize,
  bool baselines, const std::string& input)
{
  try
  {
    if (!looksLikeSqlite(store))
    {
      return false;
    }
    const StoreInfo existing = readStoreInfo(store);
    return existing.complete &&
      store::buildSettings(existing.volume, existing.volume.kind(), existing.brickSize, existing.baselines,
        existing.input) == store::buildSettings(info, kind, brickSize, baselines, input);
  }
  catch (const std::exception&)
  {
    return false;
  }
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
    const bool named = info.input.size() >= suffix.size() &&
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
  const auto brickRows = [&](int level)
  { return (levelDims(volume.dims, level).z + first.brickSize - 1) / first.brickSize; };
  int rootLevel = firstLevel;
  for (const LevelShape& shape : shapes)
  {
    rootLevel = std::max(rootLevel, shape.level);
  }
  // Every piece must have its first-level slabs; levels above, while every piece has its rows
  // of them (ranks that ran together make some), are taken too; the merge makes the rest.
  const auto piecesHave = [&](int level)
  {
    for (int i = 0; i < pieces; ++i)
    {
      const auto [begin, end] = pieceSlabs(brickRows(level), i, pieces);
      if (begin < end && infos[static_cast<size_t>(i)].progress.rows(level) < end)
      {
        return false;
      }
    }
    return true;
  };
  for (int i = 0; i < pieces; ++i)
  {
    const int done = infos[static_cast<size_t>(i)].progress.rows(firstLevel);
    const auto [begin, end] = pieceSlabs(brickRows(firstLevel), i, pieces);
    if (begin < end && done < end)
    {
      throw StoreError(storePiecePath(store, i, pieces) + ": " + pieceName(i, pieces) + " is unfinished (" +
        std::to_string(std::max(0, done - begin)) + " of its " + std::to_string(end - begin) +
        " slabs): convert it again to resume it");
    }
  }
  int lastTaken = firstLevel;
  while (lastTaken < rootLevel && piecesHave(lastTaken + 1))
  {
    ++lastTaken;
  }
  /// What the store has once the pieces up to i are in it.
  const auto progressTo = [&](int i)
  {
    BuildProgress progress = infos[static_cast<size_t>(i)].progress;
    progress.rowsDone.resize(static_cast<size_t>(rootLevel + 1), 0);
    for (int level = firstLevel; level <= rootLevel; ++level)
    {
      progress.rowsDone[static_cast<size_t>(level)] =
        level <= lastTaken ? pieceSlabs(brickRows(level), i, pieces).second : 0;
    }
    return progress;
  };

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
        const auto [begin, end] = pieceSlabs(brickRows(firstLevel), i, pieces);
        if (end <= done || begin == end)
        {
          continue;
        }
        if (begin != done)
        {
          throw StoreError(store + ": an earlier merge left " + std::to_string(done) + " slabs, not a piece's end");
        }
        writer.takePiece(storePiecePath(store, i, pieces), progressTo(i));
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
