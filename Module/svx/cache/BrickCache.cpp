#include "BrickCache.h"

#include "../store/BrickRecords.h"

#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cstring>
#include <list>
#include <unordered_map>

namespace svx
{

namespace
{
/// Decoded bricks the loading threads keep for their neighbours' aprons: 32 MiB drew the first
/// frame of a 1024^3 label store as fast as 64 did (16: 10 % slower, 4: twice as slow), and
/// every renderer, each rank of a parallel server's, keeps that much less (33 MiB there).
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

/// Decoded bricks the loading threads share for their neighbours' aprons, least recently used
/// out first. A brick stays alive while a thread copies from it, even once evicted.
struct BrickCache::DecodedCache
{
  using Entry = std::pair<uint64_t, std::shared_ptr<const DecodedBrick>>;
  std::mutex mutex;
  std::list<Entry> entries; ///< most recent at the front
  std::unordered_map<uint64_t, std::list<Entry>::iterator> byKey;
  size_t bytes = 0;

  /// Once the loads are done: the aprons of the next loads are decoded again.
  void clear()
  {
    const std::lock_guard<std::mutex> lock(mutex);
    entries.clear();
    byKey.clear();
    bytes = 0;
  }

  std::shared_ptr<const DecodedBrick> find(uint64_t key)
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = byKey.find(key);
    if (it == byKey.end())
    {
      return nullptr;
    }
    entries.splice(entries.begin(), entries, it->second);
    return it->second->second;
  }

  void add(uint64_t key, const std::shared_ptr<const DecodedBrick>& brick)
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (byKey.count(key))
    {
      return; // decoded by another thread meanwhile
    }
    bytes += brick->byteCount();
    entries.emplace_front(key, brick);
    byKey[key] = entries.begin();
    while (bytes > DecodedBudget && entries.size() > 27)
    {
      bytes -= entries.back().second->byteCount();
      byKey.erase(entries.back().first);
      entries.pop_back();
    }
  }
};

BrickCache::BrickCache(
  std::shared_ptr<const VolumeSource> volume, Representation representation, size_t budgetBytes, int threads)
  : Volume(std::move(volume))
  , Layout(layoutFor(*Volume, representation))
  , Budget(budgetBytes)
  , Bricks(bricksOf(*Volume, representation))
  , Decoded(std::make_unique<DecodedCache>())
  , Pool(Layout.bytes, std::min(budgetBytes, std::max<size_t>(Bricks, 1) * Layout.bytes))
  , Bytes(new uint8_t[static_cast<size_t>(Pool.capacity()) * Layout.bytes])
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
  const std::lock_guard<std::mutex> lock(Mutex);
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
        updateVisibility(Layout, *Visible, writableSlot(s));
      }
    }
  }
}

std::optional<int> BrickCache::use(const BrickKey& key)
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Pool.use(key);
}

bool BrickCache::place(const BrickKey& key, const std::vector<uint8_t>& slot)
{
  // Under Mutex. A slot this frame has not used: the rays of a frame being drawn read only the
  // slots it used, so this one can be written while they run.
  if (Pool.use(key))
  {
    return true; // installed already (asked for twice)
  }
  const std::optional<int> into = Pool.allocate(key);
  if (!into)
  {
    return false; // every slot is in use by this frame: asked for again by the next
  }
  std::memcpy(writableSlot(*into), slot.data(), Layout.bytes);
  updateVisibility(Layout, *Visible, writableSlot(*into));
  Peak = std::max(Peak, Pool.residentBytes());
  return true;
}

void BrickCache::rethrowLoadingError() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  if (Error)
  {
    std::rethrow_exception(Error);
  }
}

int BrickCache::loadNow(const BrickKey& key)
{
  if (const std::optional<int> slot = use(key))
  {
    return *slot;
  }
  std::unique_ptr<BrickReader> reader = Volume->openBrickReader();
  std::vector<uint8_t> bytes;
  read(*reader, key, bytes);
  const std::lock_guard<std::mutex> lock(Mutex);
  if (!place(key, bytes))
  {
    throw std::runtime_error("the brick cache's budget is too small for this view");
  }
  return *Pool.use(key);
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
  Loaded.wait_for(lock, timeout, [&] { return Error || (Wanted.empty() && InFlight.empty()); });
}

bool BrickCache::idle() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Wanted.empty() && InFlight.empty();
}

size_t BrickCache::residentBytes() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Pool.residentBytes();
}

size_t BrickCache::residentBytesPeak() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Peak;
}

uint64_t BrickCache::bricksLoaded() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Pool.bricksLoaded();
}

uint64_t BrickCache::bricksEvicted() const
{
  const std::lock_guard<std::mutex> lock(Mutex);
  return Pool.bricksEvicted();
}

void BrickCache::read(BrickReader& reader, const BrickKey& key, std::vector<uint8_t>& slot) const
{
  const Dims dims = levelDims(Volume->info().dims, key.level);
  const int brickSize = Volume->brickSize();
  std::vector<std::shared_ptr<const DecodedBrick>> used; // alive while fillSlot copies
  const auto brickAt = [&](const Dims& coord) -> const DecodedBrick&
  {
    BrickKey k = key;
    k.coord = coord;
    std::shared_ptr<const DecodedBrick> brick = Decoded->find(k.packed());
    if (!brick)
    {
      auto decoded = std::make_shared<DecodedBrick>();
      const BrickBox box = brickBox(dims, brickSize, coord);
      decoded->lo = box.lo;
      decoded->hi = box.hi;
      if (key.representation == Representation::Split)
      {
        decoded->split = reader.splitBrick(key.level, coord);
      }
      else
      {
        decoded->values = reader.valueBrick(key.representation, key.level, coord);
      }
      Decoded->add(k.packed(), decoded);
      brick = std::move(decoded);
    }
    used.push_back(brick);
    return *used.back();
  };
  slot.resize(Layout.bytes);
  fillSlot(Layout, dims, key.coord, brickAt, slot.data());
}

void BrickCache::work()
{
  std::unique_ptr<BrickReader> reader;
  std::vector<uint8_t> slot; // this thread's staging, used again
  std::unique_lock<std::mutex> lock(Mutex);
  for (;;)
  {
    WorkReady.wait(lock, [&] { return Stopping || (!Wanted.empty() && !Error); });
    if (Stopping)
    {
      return;
    }
    const BrickKey key = Wanted.front();
    Wanted.pop_front();
    if (Pool.holds(key) || !InFlight.insert(key.packed()).second)
    {
      continue;
    }
    lock.unlock();
    std::exception_ptr error;
    try
    {
      if (!reader)
      {
        reader = Volume->openBrickReader();
      }
      read(*reader, key, slot);
    }
    catch (...)
    {
      error = std::current_exception();
    }
    lock.lock();
    InFlight.erase(key.packed());
    if (error && !Error)
    {
      Error = error;
    }
    if (!error)
    {
      place(key, slot);
    }
    if (Wanted.empty() && InFlight.empty())
    {
      // Every brick asked for is in: the decoded neighbours are scratch of the loading, not
      // memory an idle renderer keeps (32 MiB for each, each rank's of a parallel server).
      Decoded->clear();
      std::vector<uint8_t>().swap(slot);
#ifdef __GLIBC__
      // glibc keeps what was freed for later allocations; the decoded bricks were many.
      malloc_trim(0);
#endif
    }
    Loaded.notify_all();
  }
}

} // namespace svx
