/**
 * @file BrickCache.h
 * @brief The out-of-core brick cache (issue 10): the pool's slots (BrickPool.h, BrickSlot.h)
 * filled by background threads that read and decode the bricks a frame asks for, best first,
 * each with its own reader of the volume. The thread that renders owns the pool: it pins the
 * bricks a frame uses and never waits for the disk unless asked to; the loading threads put
 * each brick they read into a slot the frame being drawn does not use.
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
  int capacity() const { return Pool.capacity(); } // fixed at construction
  /// The budget holds every brick of the representation.
  bool holdsEverything() const { return static_cast<size_t>(Pool.capacity()) >= Bricks; }
  size_t brickCount() const { return Bricks; } ///< of the representation
  const uint8_t* bytes() const { return Bytes.get(); }
  const uint8_t* slotData(int slot) const { return Bytes.get() + static_cast<size_t>(slot) * Layout.bytes; }

  /// Starts a frame; a transfer function other than the last frame's recomputes the macro
  /// visibility of every resident slot.
  void beginFrame(const VisibleCodes& visible);
  /// The slot of a resident brick, pinned for this frame; nullopt when it is not resident.
  std::optional<int> use(const BrickKey& key);
  /// Reads and installs a brick on this thread (the root, which every frame needs).
  int loadNow(const BrickKey& key);
  /// The bricks to load, in this order (replacing earlier wishes; bricks being read finish).
  /// The loading threads put each into a slot that the frame being drawn has not used.
  void request(std::vector<BrickKey> keys);
  /// Waits at most `timeout`, or until nothing more is coming or a loading thread failed.
  void waitForLoaded(std::chrono::milliseconds timeout);
  /// Rethrows the first error of a loading thread (a damaged brick, say).
  void rethrowLoadingError() const;
  /// Nothing asked for or being read.
  bool idle() const;

  size_t residentBytes() const;
  size_t residentBytesPeak() const;
  uint64_t bricksLoaded() const;
  uint64_t bricksEvicted() const;

private:
  void work();
  /// A brick's slot contents into `slot`, read with `reader` (its neighbours' faces from the
  /// decoded bricks the threads share).
  void read(BrickReader& reader, const BrickKey& key, std::vector<uint8_t>& slot) const;
  /// Puts loaded slot contents into the pool (Mutex held); false when every slot is in use.
  bool place(const BrickKey& key, const std::vector<uint8_t>& slot);
  uint8_t* writableSlot(int slot) { return Bytes.get() + static_cast<size_t>(slot) * Layout.bytes; }
  struct DecodedCache;

  std::shared_ptr<const VolumeSource> Volume;
  SlotLayout Layout;
  size_t Budget;
  size_t Bricks; ///< of the representation
  std::unique_ptr<DecodedCache> Decoded;

  /// Guards everything below: the pool's bookkeeping, which the renderer and the loading
  /// threads share (a slot's bytes are written only while no frame uses it).
  mutable std::mutex Mutex;
  BrickPool Pool;
  /// The slots' bytes, left uninitialised: memory is only taken as slots are first filled.
  std::unique_ptr<uint8_t[]> Bytes;
  size_t Peak = 0;
  /// Of the transfer function the slots' visibility is for.
  std::optional<VisibleCodes> Visible;
  std::condition_variable WorkReady;
  std::condition_variable Loaded;
  std::deque<BrickKey> Wanted;
  std::unordered_set<uint64_t> InFlight;
  std::exception_ptr Error;
  bool Stopping = false;
  std::vector<std::thread> Threads;
};

} // namespace svx
