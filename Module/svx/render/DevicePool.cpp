#include "DevicePool.h"

#include <algorithm>
#include <cstring>

namespace svx
{

DevicePool::DevicePool(
  DeviceBackend& device, const SlotLayout& layout, size_t budgetBytes, size_t bricks, size_t poolOffset)
  : Device(device)
  , Layout(layout)
  , Budget(budgetBytes)
  , Offset(poolOffset)
  , Slots(layout.bytes, std::min(budgetBytes, std::max<size_t>(bricks, 1) * layout.bytes))
  , SlotGeneration(static_cast<size_t>(Slots.capacity()), 0)
{
}

void DevicePool::beginFrame(const VisibleCodes& visible, size_t uploadLimit)
{
  Slots.beginFrame();
  const VisibleCodeView v = visible.view();
  if (Generation == 0 || VisibleBelow.size() != static_cast<size_t>(v.count) + 1 ||
    !std::equal(v.below, v.below + v.count + 1, VisibleBelow.begin()))
  {
    VisibleBelow.assign(v.below, v.below + v.count + 1);
    ++Generation;
  }
  UploadLimit = uploadLimit;
  Uploads.clear();
  FrameBricks = FrameTables = FrameUploads = FrameHits = 0;
}

std::optional<int> DevicePool::use(const BrickKey& key, const uint8_t* hostSlot, bool forced)
{
  const bool again = Slots.usedThisFrame(key);
  if (const std::optional<int> slot = Slots.use(key))
  {
    FrameHits += again ? 0 : 1;
    if (SlotGeneration[*slot] != Generation)
    {
      // Only the macro cells' visibility depends on the transfer function.
      const size_t offset = Layout.visibleOffset;
      const size_t bytes = 2 * Layout.macroCount();
      Uploads.push_back({ key.level, hostSlot + offset, Offset + static_cast<size_t>(*slot) * Layout.bytes + offset, bytes });
      FrameBricks += bytes;
      SlotGeneration[*slot] = Generation;
    }
    return slot;
  }
  if (!forced && UploadLimit && FrameBricks + Layout.bytes > UploadLimit)
  {
    return std::nullopt;
  }
  const std::optional<int> slot = Slots.allocate(key);
  if (!slot)
  {
    return std::nullopt; // every slot is this frame's
  }
  Uploads.push_back({ key.level, hostSlot, Offset + static_cast<size_t>(*slot) * Layout.bytes, Layout.bytes });
  FrameBricks += Layout.bytes;
  ++FrameUploads;
  SlotGeneration[*slot] = Generation;
  return slot;
}

void DevicePool::finishUploads(const std::vector<DevicePool*>& pools)
{
  std::vector<Upload> uploads;
  size_t bytes = 0;
  for (DevicePool* pool : pools)
  {
    uploads.insert(uploads.end(), pool->Uploads.begin(), pool->Uploads.end());
    pool->Uploads.clear();
    bytes += pool->FrameBricks;
  }
  if (uploads.empty())
  {
    return;
  }
  std::stable_sort(uploads.begin(), uploads.end(), [](const Upload& a, const Upload& b) { return a.level > b.level; });
  DeviceBackend& device = pools.front()->Device;
  uint8_t* staging = device.staging(bytes);
  size_t at = 0;
  for (const Upload& u : uploads)
  {
    std::memcpy(staging + at, u.from, u.bytes);
    device.copyToPool(at, u.poolOffset, u.bytes);
    at += u.bytes;
  }
}

const void* DevicePool::table(DeviceBackend::Table table, const void* data, size_t bytes)
{
  const size_t t = static_cast<size_t>(table);
  const uint8_t* b = static_cast<const uint8_t*>(data);
  if (!TableSet[t] || Tables[t].size() != bytes || (bytes && std::memcmp(Tables[t].data(), b, bytes) != 0))
  {
    Tables[t].assign(b, b + bytes);
    TablePointers[t] = Device.setTable(table, data, bytes);
    TableSet[t] = true;
    FrameTables += bytes;
  }
  return TablePointers[t];
}

} // namespace svx
