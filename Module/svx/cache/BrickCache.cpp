#include "BrickCache.h"

#include "../store/BrickRecords.h"

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <list>
#include <unordered_map>

namespace svx
{

namespace
{
/// Loaded bricks waiting for the renderer: beyond this, the loading threads pause.
constexpr size_t MaxReady = 64;
/// Decoded bricks each loading thread keeps for its neighbours' aprons.
constexpr size_t DecodedBudget = size_t(32) << 20;

size_t bricksOf(const VolumeSource& volume, Representation representation)
{
  size_t bricks = 0;
  for (const LevelSummary& l : volume.levels())
  {
    if (l.representation == representation)
    {
      bricks += voxelCount(blockGridDims(l.dims, volume.brickSize()));
    }
  }
  return bricks;
}

SlotLayout layoutFor(const VolumeSource& volume, Representation representation)
{
  return slotLayout(representation, volume.brickSize(), volume.info().kind() != VolumeKind::Labels);
}
} // namespace

size_t defaultMemoryBudget()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  const size_t cap = size_t(4) << 30;
  if (pages <= 0 || pageSize <= 0)
  {
    return size_t(1) << 30;
  }
  return std::min(cap, static_cast<size_t>(pages) * static_cast<size_t>(pageSize) / 4);
}

/// The decoded bricks of one loading thread, least recently used first out.
struct BrickCache::DecodedCache
{
  std::list<std::pair<uint64_t, DecodedBrick>> entries; ///< most recent at the front
  std::unordered_map<uint64_t, std::list<std::pair<uint64_t, DecodedBrick>>::iterator> byKey;
  size_t bytes = 0;

  const DecodedBrick* find(uint64_t key)
  {
    const auto it = byKey.find(key);
    if (it == byKey.end())
    {
      return nullptr;
    }
    entries.splice(entries.begin(), entries, it->second);
    return &it->second->second;
  }

  const DecodedBrick& add(uint64_t key, DecodedBrick brick)
  {
    bytes += brick.bytes.size();
    entries.emplace_front(key, std::move(brick));
    byKey[key] = entries.begin();
    while (bytes > DecodedBudget && entries.size() > 27)
    {
      bytes -= entries.back().second.bytes.size();
      byKey.erase(entries.back().first);
      entries.pop_back();
    }
    return entries.front().second;
  }
};

BrickCache::BrickCache(
  std::shared_ptr<const VolumeSource> volume, Representation representation, size_t budgetBytes, int threads)
  : Volume(std::move(volume))
  , Layout(layoutFor(*Volume, representation))
  , Budget(budgetBytes)
  , Bricks(bricksOf(*Volume, representation))
  , Pool(Layout.bytes, std::min(budgetBytes, std::max<size_t>(Bricks, 1) * Layout.bytes))
{
  for (int t = 0; t < std::max(threads, 1); ++t)
  {
    Threads.emplace_back([this] { work(); });
  }
}

BrickCache::~BrickCache()
{
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    Stopping = true;
  }
  WorkReady.notify_all();
  for (std::thread& t : Threads)
  {
    t.join();
  }
}

void BrickCache::beginFrame(const VisibleCodes& visible)
{
  Pool.beginFrame();
  const VisibleCodeView v = visible.view();
  const VisibleCodeView held = Visible ? Visible->view() : VisibleCodeView{};
  if (!Visible || held.count != v.count || !std::equal(v.below, v.below + v.count + 1, held.below))
  {
    Visible = visible;
    for (int s = 0; s < Pool.capacity(); ++s)
    {
      if (Pool.brickIn(s))
      {
        updateVisibility(Layout, *Visible, Pool.slotData(s));
      }
    }
  }
}

std::optional<int> BrickCache::use(const BrickKey& key)
{
  return Pool.use(key);
}

void BrickCache::place(const BrickKey& key, const std::vector<uint8_t>& slot, int into)
{
  std::memcpy(Pool.slotData(into), slot.data(), Layout.bytes);
  updateVisibility(Layout, *Visible, Pool.slotData(into));
  Peak = std::max(Peak, Pool.residentBytes());
  (void)key;
}

int BrickCache::install()
{
  std::deque<Loaded> ready;
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    if (Error)
    {
      std::rethrow_exception(Error);
    }
    ready.swap(Ready);
  }
  WorkReady.notify_all();
  int installed = 0;
  for (const Loaded& l : ready)
  {
    if (Pool.use(l.key))
    {
      continue; // installed already (asked for twice)
    }
    const std::optional<int> slot = Pool.allocate(l.key);
    if (!slot)
    {
      continue; // every slot is in use by this frame: asked for again next frame
    }
    place(l.key, l.slot, *slot);
    ++installed;
  }
  return installed;
}

int BrickCache::loadNow(const BrickKey& key)
{
  if (const std::optional<int> slot = Pool.use(key))
  {
    return *slot;
  }
  std::unique_ptr<BrickReader> reader = Volume->openBrickReader();
  DecodedCache decoded;
  const std::vector<uint8_t> bytes = read(*reader, decoded, key);
  const std::optional<int> slot = Pool.allocate(key);
  if (!slot)
  {
    throw std::runtime_error("the brick cache's budget is too small for this view");
  }
  place(key, bytes, *slot);
  return *slot;
}

void BrickCache::request(std::vector<BrickKey> keys)
{
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    Wanted.assign(keys.begin(), keys.end());
  }
  WorkReady.notify_all();
}

void BrickCache::waitForLoaded(std::chrono::milliseconds timeout)
{
  std::unique_lock<std::mutex> lock(Mutex);
  LoadedReady.wait_for(
    lock, timeout, [&] { return Ready.size() >= MaxReady || Error || (Wanted.empty() && InFlight.empty()); });
}

bool BrickCache::idle() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Wanted.empty() && InFlight.empty() && Ready.empty();
}

std::vector<uint8_t> BrickCache::read(BrickReader& reader, DecodedCache& decoded, const BrickKey& key) const
{
  const Dims dims = levelDims(Volume->info().dims, key.level);
  const int brickSize = Volume->brickSize();
  const auto brickAt = [&](const Dims& coord) -> const DecodedBrick&
  {
    BrickKey k = key;
    k.coord = coord;
    if (const DecodedBrick* found = decoded.find(k.packed()))
    {
      return *found;
    }
    DecodedBrick brick;
    const BrickBox box = brickBox(dims, brickSize, coord);
    brick.lo = box.lo;
    brick.hi = box.hi;
    if (key.representation == Representation::Split)
    {
      const std::vector<SplitVoxel> cells = reader.splitBrick(key.level, coord);
      brick.bytes.resize(cells.size() * sizeof(SplitVoxel));
      std::memcpy(brick.bytes.data(), cells.data(), brick.bytes.size());
    }
    else
    {
      const std::vector<uint16_t> cells = reader.valueBrick(key.representation, key.level, coord);
      brick.bytes.resize(cells.size() * sizeof(uint16_t));
      std::memcpy(brick.bytes.data(), cells.data(), brick.bytes.size());
    }
    return decoded.add(k.packed(), std::move(brick));
  };
  std::vector<uint8_t> slot(Layout.bytes);
  fillSlot(Layout, dims, key.coord, brickAt, slot.data());
  return slot;
}

void BrickCache::work()
{
  std::unique_ptr<BrickReader> reader;
  DecodedCache decoded;
  std::unique_lock<std::mutex> lock(Mutex);
  for (;;)
  {
    WorkReady.wait(lock, [&] { return Stopping || (!Wanted.empty() && Ready.size() < MaxReady && !Error); });
    if (Stopping)
    {
      return;
    }
    const BrickKey key = Wanted.front();
    Wanted.pop_front();
    const bool waiting = std::any_of(Ready.begin(), Ready.end(), [&](const Loaded& l) { return l.key == key; });
    if (waiting || !InFlight.insert(key.packed()).second)
    {
      continue;
    }
    lock.unlock();
    Loaded loaded;
    loaded.key = key;
    std::exception_ptr error;
    try
    {
      if (!reader)
      {
        reader = Volume->openBrickReader();
      }
      loaded.slot = read(*reader, decoded, key);
    }
    catch (...)
    {
      error = std::current_exception();
    }
    lock.lock();
    InFlight.erase(key.packed());
    if (error)
    {
      if (!Error)
      {
        Error = error;
      }
    }
    else
    {
      Ready.push_back(std::move(loaded));
    }
    LoadedReady.notify_all();
  }
}

} // namespace svx
