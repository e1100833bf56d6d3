/**
 * @file BrickPool.h
 * @brief The bookkeeping of the out-of-core brick cache (issue 10): fixed-size slots under a
 * byte budget, one brick each, evicted least recently used first, never while the frame being
 * drawn uses them. Only the bookkeeping: whoever holds the slots' bytes (the brick cache's flat
 * array in host memory, the device pool's in device memory) addresses them by slot index.
 *
 * A frame calls beginFrame(), then use() for every brick of its cut: a resident brick is found
 * and pinned for the frame; a missing one is given a slot by allocate() (a free slot, else the
 * least recently used unpinned one, whose brick is evicted) once its cells are at hand.
 */
#pragma once

#include "../octree/LevelLayout.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace svx
{

/// A brick of a level of a representation.
struct BrickKey
{
  Representation representation = Representation::Split;
  int level = 0;
  Dims coord{ 0 };

  /// 2 bits of representation, 6 of level, 18 for each coordinate.
  uint64_t packed() const;
  bool operator==(const BrickKey& other) const { return packed() == other.packed(); }
};

class BrickPool
{
public:
  /// slotBytes: one brick's cells; budgetBytes: what all slots may take together. Throws
  /// std::invalid_argument when not even one slot fits.
  BrickPool(size_t slotBytes, size_t budgetBytes);

  int capacity() const { return static_cast<int>(Keys.size()); }
  size_t slotBytes() const { return SlotBytes; }
  /// Bytes of the slots that hold a brick (never more than the budget).
  size_t residentBytes() const { return static_cast<size_t>(residentBricks()) * SlotBytes; }
  int residentBricks() const { return capacity() - static_cast<int>(Free.size()); }
  uint64_t frame() const { return Frame; }

  /// Starts a frame: what the previous frame pinned may be evicted again.
  void beginFrame();
  /// The slot holding the brick, now pinned for this frame; nullopt when it is not resident.
  std::optional<int> use(const BrickKey& key);
  /// Whether the brick is resident (without using it).
  bool holds(const BrickKey& key) const { return SlotOf.count(key.packed()) != 0; }
  /// Whether this frame has used the brick already (use() or allocate()).
  bool usedThisFrame(const BrickKey& key) const
  {
    const auto it = SlotOf.find(key.packed());
    return it != SlotOf.end() && LastUsed[it->second] == Frame;
  }
  /// A slot for a brick that is not resident, pinned for this frame: a free slot, else the
  /// least recently used one that this frame has not used (its brick is evicted). nullopt when
  /// every slot is pinned by this frame: the cut does not fit the budget.
  std::optional<int> allocate(const BrickKey& key);
  /// The brick a slot holds, if any.
  std::optional<BrickKey> brickIn(int slot) const;

  uint64_t bricksLoaded() const { return Loaded; }
  uint64_t bricksEvicted() const { return Evicted; }

private:
  /// The least recently used slot is at the list's head, the most recent at its tail.
  void unlink(int slot);
  void appendToTail(int slot);

  size_t SlotBytes;
  std::vector<uint64_t> Keys; ///< packed key per slot; Empty when free
  std::vector<uint64_t> LastUsed;
  std::vector<int> Previous;
  std::vector<int> Next;
  int Head = -1;
  int Tail = -1;
  std::vector<int> Free;
  std::unordered_map<uint64_t, int> SlotOf;
  uint64_t Frame = 1;
  uint64_t Loaded = 0;
  uint64_t Evicted = 0;
};

} // namespace svx
