/**
 * @file StoreReader.h
 * @brief Reading a store: its metadata and statistics at once, its levels when asked.
 */
#pragma once

#include "../octree/SplitVoxelLevel.h"
#include "Sqlite.h"
#include "../Parallel.h"
#include "Store.h"
#include "../octree/ValueLevel.h"

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace svx
{
namespace store
{
struct StoredBrick;
}

class StoreReader
{
public:
  /// What reading the levels of a store still being converted does.
  enum class Incomplete
  {
    Refuse,       ///< throw StoreError (the default: nothing half-made passes for a result)
    ReadWhatIsThere ///< read the bricks written so far; cells of the others are empty (the
                    ///< data value 0, else the lowest value) and their ranges say so
  };
  /// Opens a store read-only and checks its metadata. Throws StoreError.
  explicit StoreReader(const std::string& path, Incomplete incomplete = Incomplete::Refuse);

  const StoreInfo& info() const { return Info; }
  /// A whole level, decoded; throws StoreError when the store is incomplete (unless asked to
  /// read what is there), lacks the level or holds a damaged brick. Safe to call from several
  /// threads. Each read is one SQLite read transaction: a consistent state of a store that
  /// another process is writing.
  SplitVoxelLevel readSplitLevel(int level);
  ValueLevel readValueLevel(Representation representation, int level);
  /// One brick of a level, its cells x fastest over brickBox(level dims, brickSize, coord):
  /// what the brick cache loads. The same checks, and the same rules for incomplete stores, as
  /// whole levels.
  std::vector<SplitVoxel> readSplitBrick(int level, const Dims& coord);
  std::vector<uint16_t> readValueBrick(Representation representation, int level, const Dims& coord);
  /// Smallest and largest code of every brick of a level (x-fastest), from the statistics
  /// stored with the bricks.
  std::vector<std::pair<uint16_t, uint16_t>> readBrickRanges(Representation representation, int level);
  /// Stored bytes of every brick of a level (x-fastest; 0 for a uniform brick): what reading and
  /// drawing each costs, for splitting the store into pieces (Pieces.h).
  std::vector<size_t> readBrickBytes(Representation representation, int level);
  /// Decodes every brick of the store one at a time, verifying its checksums and value codes;
  /// throws StoreError naming the first damaged brick (its level and position). Works on
  /// incomplete stores too (it checks the bricks they hold). Returns the bricks checked.
  size_t check(const TaskOptions& options = {});

private:
  void requireComplete() const;
  /// Calls visit(index, brick) for every stored brick row of a level, index x-fastest in its grid.
  void visitBrickRows(
    Representation representation, int level, const std::function<void(size_t, const store::StoredBrick&)>& visit);

  /// The code missing bricks read as, when the store is incomplete and that is allowed.
  std::optional<uint16_t> missingCode() const;

  std::string Path;
  Incomplete WhenIncomplete;
  std::unique_ptr<SqliteDatabase> Db;
  StoreInfo Info;
  std::mutex Mutex;
};

} // namespace svx
