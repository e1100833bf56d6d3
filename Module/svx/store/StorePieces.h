/**
 * @file StorePieces.h
 * @brief A store converted in pieces, one per process (ranks of `mpirun`, or separate runs of
 * `svx convert --piece I --pieces N`), then merged into one store.
 *
 * Piece i of n is an unfinished store of its own beside the output (storePiecePath), holding
 * the first split level's slabs pieceSlabs(i, n) (and the pyramid rows under them): the rows a
 * serial build makes there from the same input, given the same codec. The merge takes the
 * pieces' rows in slab order, one piece per transaction with the progress it completes, then
 * makes the coarser levels as a serial build does; so it resumes after a kill, and the store
 * is the serial build's brick for brick. A piece's input description says which piece it is,
 * so that the pieces of another split, or another input, are refused instead of mixed.
 */
#pragma once

#include "../Parallel.h"

#include <string>
#include <utility>

namespace svx
{

/// Where piece `piece` (from 0) of `pieces` of the store at `store` is built: beside it.
std::string storePiecePath(const std::string& store, int piece, int pieces);
/// The first-level slabs [first, second) of a piece: the slabs in even runs, in order.
std::pair<int, int> pieceSlabs(int slabCount, int piece, int pieces);
/// The input description a piece records: the whole build's, and which piece it is.
std::string pieceInput(const std::string& input, int piece, int pieces);

/// Merges the complete pieces 0 to pieces - 1 of `store` into it and builds its coarser levels,
/// resuming a merge that stopped; then removes the pieces. Returns "merged", "resumed" or "up
/// to date". Throws StoreError naming a missing, unfinished or mismatched piece (and leaves
/// every piece as it was).
std::string mergeStorePieces(const std::string& store, int pieces, const TaskOptions& options = {});

} // namespace svx
