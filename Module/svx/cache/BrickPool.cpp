#include "BrickPool.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace svx
{

namespace
{
constexpr uint64_t Empty = std::numeric_limits<uint64_t>::max();
constexpr int CoordinateBits = 18;
} // namespace

uint64_t BrickKey::packed() const
{
  const auto within = [](int v, int bits) { return v >= 0 && v < (1 << bits); };
  if (!within(level, 6) || !within(coord.x, CoordinateBits) || !within(coord.y, CoordinateBits) ||
    !within(coord.z, CoordinateBits))
  {
    throw std::invalid_argument("brick key out of range: level " + std::to_string(level) + ", brick (" +
      std::to_string(coord.x) + ", " + std::to_string(coord.y) + ", " + std::to_string(coord.z) + ")");
  }
  return (static_cast<uint64_t>(representation) << 60) | (static_cast<uint64_t>(level) << 54) |
    (static_cast<uint64_t>(coord.z) << 36) | (static_cast<uint64_t>(coord.y) << 18) | static_cast<uint64_t>(coord.x);
}

BrickPool::BrickPool(size_t slotBytes, size_t budgetBytes)
  : SlotBytes(slotBytes)
{
  if (slotBytes == 0 || budgetBytes < slotBytes)
  {
    throw std::invalid_argument("a brick pool of " + std::to_string(budgetBytes) + " bytes holds no brick of " +
      std::to_string(slotBytes) + " bytes");
  }
  const size_t slots = budgetBytes / slotBytes;
  if (slots > static_cast<size_t>(std::numeric_limits<int>::max()))
  {
    throw std::invalid_argument("a brick pool of more than 2^31 slots");
  }
  Keys.assign(slots, Empty);
  LastUsed.assign(slots, 0);
  Previous.assign(slots, -1);
  Next.assign(slots, -1);
  for (size_t s = slots; s-- > 0;)
  {
    Free.push_back(static_cast<int>(s)); // slot 0 is handed out first
  }
}

void BrickPool::beginFrame()
{
  ++Frame;
}

void BrickPool::unlink(int slot)
{
  (Previous[slot] >= 0 ? Next[Previous[slot]] : Head) = Next[slot];
  (Next[slot] >= 0 ? Previous[Next[slot]] : Tail) = Previous[slot];
  Previous[slot] = Next[slot] = -1;
}

void BrickPool::appendToTail(int slot)
{
  Previous[slot] = Tail;
  Next[slot] = -1;
  (Tail >= 0 ? Next[Tail] : Head) = slot;
  Tail = slot;
}

std::optional<int> BrickPool::use(const BrickKey& key)
{
  const auto it = SlotOf.find(key.packed());
  if (it == SlotOf.end())
  {
    return std::nullopt;
  }
  const int slot = it->second;
  LastUsed[slot] = Frame;
  unlink(slot);
  appendToTail(slot);
  return slot;
}

std::optional<int> BrickPool::allocate(const BrickKey& key)
{
  const uint64_t packed = key.packed();
  if (SlotOf.count(packed))
  {
    throw std::logic_error("BrickPool::allocate: the brick is resident already");
  }
  int slot = -1;
  if (!Free.empty())
  {
    slot = Free.back();
    Free.pop_back();
  }
  else
  {
    // The list is ordered by last use: if its head was used this frame, every slot was.
    if (Head < 0 || LastUsed[Head] == Frame)
    {
      return std::nullopt;
    }
    slot = Head;
    SlotOf.erase(Keys[slot]);
    unlink(slot);
    ++Evicted;
  }
  Keys[slot] = packed;
  SlotOf[packed] = slot;
  LastUsed[slot] = Frame;
  appendToTail(slot);
  ++Loaded;
  return slot;
}

std::optional<BrickKey> BrickPool::brickIn(int slot) const
{
  if (slot < 0 || slot >= capacity() || Keys[slot] == Empty)
  {
    return std::nullopt;
  }
  const uint64_t k = Keys[slot];
  const uint64_t mask = (1u << CoordinateBits) - 1;
  BrickKey key;
  key.representation = static_cast<Representation>(k >> 60);
  key.level = static_cast<int>((k >> 54) & 63);
  key.coord = Dims(static_cast<int>(k & mask), static_cast<int>((k >> 18) & mask), static_cast<int>((k >> 36) & mask));
  return key;
}

} // namespace svx
