/**
 * @file StoreBuild.h
 * @brief Test helper: build a store from an in-memory volume slab by slab, as a streamed
 * conversion does, resuming whatever an earlier build left.
 */
#pragma once

#include "svx/octree/Conversion.h"
#include "svx/octree/OctreeBuilder.h"
#include "svx/store/StorePieces.h"
#include "svx/store/StoreWriter.h"

#include <memory>
#include <string>

namespace svx::test
{

/// Returns the writer's state on opening (New, Resumable or UpToDate). With pieces > 1: builds
/// piece `piece` of the store at `path` alone (StorePieces.h), for mergeStorePieces; its codec
/// is the whole volume's, as the ranks of a parallel conversion agree on it.
inline StoreWriter::State buildStore(const std::string& path, const std::vector<uint8_t>& values, const Dims& dims,
  VolumeKind kind, const OctreeOptions& octree, const TaskOptions& options = {}, int piece = 0, int pieces = 1)
{
  VolumeInfo info;
  info.dims = dims;
  info.fit = octree.fit.forKind(kind);
  const bool inPieces = pieces > 1;
  StoreWriter writer(inPieces ? storePiecePath(path, piece, pieces) : path, info, kind, octree.brickSize,
    octree.baselines, inPieces ? pieceInput("test input", piece, pieces) : "test input", options);
  const StoreWriter::State state = writer.state();
  if (state == StoreWriter::State::UpToDate)
  {
    return state;
  }
  if (state == StoreWriter::State::New)
  {
    info.codec = makeCodec(kind, values.data(), values.size());
    writer.create(info, octreeLevels(dims, octree.fit.blockSize, octree.brickSize, octree.baselines));
  }
  else
  {
    info = writer.resumedInfo();
  }
  std::vector<uint16_t> codes(values.size());
  encodeValues(values.data(), values.size(), info.codec, codes.data());
  OctreeBuilder builder(info, octree.brickSize, octree.baselines, writer, options);
  if (inPieces)
  {
    builder.setPiece(piece, pieces);
  }
  const size_t slice = static_cast<size_t>(dims.x) * dims.y;
  for (int slab = builder.firstPendingSlab(); slab < builder.slabEnd(); ++slab)
  {
    // Only the slices the slab asks for, as a streamed reader would give them.
    const auto [z0, z1] = builder.slabInput(slab);
    const std::vector<uint16_t> part(codes.begin() + slice * z0, codes.begin() + slice * z1);
    builder.addSlab(slab, SlabView<uint16_t>(part.data(), dims, z0, z1));
  }
  if (!inPieces)
  {
    builder.buildCoarserLevels();
  }
  return state;
}

/// The pieces of a store built as ranks that run together build them (vtkSplitVoxelConverter
/// under mpirun): each its slabs, then each its rows of every level up to lastPieceLevel, level
/// by level, from the level below read across the pieces.
inline void buildPiecesTogether(const std::string& path, const std::vector<uint8_t>& values, const Dims& dims,
  VolumeKind kind, const OctreeOptions& octree, int pieces)
{
  VolumeInfo info;
  info.dims = dims;
  info.fit = octree.fit.forKind(kind);
  info.codec = makeCodec(kind, values.data(), values.size());
  std::vector<uint16_t> codes(values.size());
  encodeValues(values.data(), values.size(), info.codec, codes.data());
  std::vector<std::unique_ptr<StoreWriter>> writers;
  std::vector<std::unique_ptr<OctreeBuilder>> builders;
  for (int i = 0; i < pieces; ++i)
  {
    writers.push_back(std::make_unique<StoreWriter>(storePiecePath(path, i, pieces), info, kind, octree.brickSize,
      octree.baselines, pieceInput("test input", i, pieces)));
    if (writers.back()->state() == StoreWriter::State::New)
    {
      writers.back()->create(info, octreeLevels(dims, octree.fit.blockSize, octree.brickSize, octree.baselines));
    }
    builders.push_back(
      std::make_unique<OctreeBuilder>(info, octree.brickSize, octree.baselines, *writers.back(), TaskOptions{}));
    OctreeBuilder& builder = *builders.back();
    builder.setPiece(i, pieces);
    for (int slab = builder.firstPendingSlab(); slab < builder.slabEnd(); ++slab)
    {
      const auto [z0, z1] = builder.slabInput(slab);
      builder.addSlab(slab, SlabView<uint16_t>(codes.data() + static_cast<size_t>(dims.x) * dims.y * z0, dims, z0, z1));
    }
  }
  StorePiecesReader finer(path, pieces);
  for (int level = builders[0]->firstLevel() + 1; level <= builders[0]->lastPieceLevel(); ++level)
  {
    for (auto& builder : builders)
    {
      builder->buildPieceLevel(level, finer);
    }
  }
}

} // namespace svx::test
