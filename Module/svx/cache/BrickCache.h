/**
 * @file BrickCache.h
 * @brief The out-of-core brick cache (issue 10): the pool's slots (BrickPool.h, BrickSlot.h)
 * filled by background threads that read and decode the bricks a frame asks for, best first,
 * each with its own reader of the volume. The thread that renders owns the pool: it pins the
 * bricks a frame uses, installs the loaded ones between frames, and never waits for the disk
 * unless asked to.
 */
#pragma once

#include "../octree/VolumeSource.h"
#include "BrickPool.h"
#include "BrickSlot.h"

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_set>
#include <vector>

namespace svx
{

/// A quarter of the machine's physical memory, at most 4 GiB.
size_t defaultMemoryBudget();

class BrickCache
{
public:
  /// Slots for the bricks of one representation within `budgetBytes` (never more slots than
  /// the representation has bricks); `threads` loading threads. Throws std::invalid_argument
  /// when the budget holds no slot.
  BrickCache(std::shared_ptr<const VolumeSource> volume, Representation representation, size_t budgetBytes,
    int threads = 2);
  ~BrickCache();
  BrickCache(const BrickCache&) = delete;
  BrickCache& operator=(const BrickCache&) = delete;

  Representation representation() const { return Layout.representation; }
  const SlotLayout& layout() const { return Layout; }
  size_t budgetBytes() const { return Budget; }
  int capacity() const { return Pool.capacity(); }
  /// The budget holds every brick of the representation.
  bool holdsEverything() const { return static_cast<size_t>(Pool.capacity()) >= Bricks; }
  const uint8_t* bytes() const { return Pool.slotData(0); }

  /// Starts a frame; a transfer function other than the last frame's recomputes the macro
  /// visibility of every resident slot.
  void beginFrame(const VisibleCodes& visible);
  /// The slot of a resident brick, pinned for this frame; nullopt when it is not resident.
  std::optional<int> use(const BrickKey& key);
  /// Moves the bricks loaded since the last call into slots that this frame has not used
  /// (pinned for it); returns how many. Rethrows the first error of a loading thread. Between
  /// frames too: the bricks then count as used by the last frame.
  int install();
  /// Reads and installs a brick on this thread (the root, which every frame needs).
  int loadNow(const BrickKey& key);
  /// The bricks to load, in this order (replacing earlier wishes; bricks being read finish).
  void request(std::vector<BrickKey> keys);
  /// Waits at most `timeout` for loaded bricks: returns early once a batch is ready to install
  /// (as many as the loading threads hold before pausing), when nothing more is coming, or on
  /// an error.
  void waitForLoaded(std::chrono::milliseconds timeout);
  /// Nothing asked for, being read or waiting to be installed.
  bool idle() const;

  size_t residentBytes() const { return Pool.residentBytes(); }
  size_t residentBytesPeak() const { return Peak; }
  uint64_t bricksLoaded() const { return Pool.bricksLoaded(); }
  uint64_t bricksEvicted() const { return Pool.bricksEvicted(); }

private:
  struct Loaded
  {
    BrickKey key;
    std::vector<uint8_t> slot;
  };
  void work();
  /// A brick's slot contents, read with `reader` (neighbours from `decoded`, its own cache).
  struct DecodedCache;
  std::vector<uint8_t> read(BrickReader& reader, DecodedCache& decoded, const BrickKey& key) const;
  void place(const BrickKey& key, const std::vector<uint8_t>& slot, int into);

  std::shared_ptr<const VolumeSource> Volume;
  SlotLayout Layout;
  size_t Budget;
  size_t Bricks; ///< of the representation
  BrickPool Pool;
  size_t Peak = 0;
  /// Of the transfer function the slots' visibility is for.
  std::optional<VisibleCodes> Visible;

  mutable std::mutex Mutex;
  std::condition_variable WorkReady;
  std::condition_variable LoadedReady;
  std::deque<BrickKey> Wanted;
  std::unordered_set<uint64_t> InFlight;
  std::deque<Loaded> Ready;
  std::exception_ptr Error;
  bool Stopping = false;
  std::vector<std::thread> Threads;
};

} // namespace svx
