/**
 * @file DevicePool.h
 * @brief The host side of the device brick pool (issue 11): which of a frame's bricks are on
 * the device already, which to upload and in what order, staged through the backend's
 * page-locked buffer; and the frame's tables (cut, index, transfer function), uploaded only
 * when they change. The device's slots are laid out as the brick cache's (BrickSlot.h) under
 * their own budget; a slot is uploaded from the brick cache's copy of the brick, so a brick is
 * uploaded once while it stays resident, and again only as far as the transfer function's
 * visibility of its macro cells changed.
 */
#pragma once

#include "../cache/BrickPool.h"
#include "../cache/BrickSlot.h"
#include "DeviceBackend.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace svx
{

class DevicePool
{
public:
  /// Slots laid out as `layout` within `budgetBytes` of `device` memory, never more than
  /// `bricks`, from `poolOffset` in the device's pool (which the caller allocates to hold every
  /// pool it places there: bytes()). Throws std::invalid_argument when the budget holds no slot.
  DevicePool(DeviceBackend& device, const SlotLayout& layout, size_t budgetBytes, size_t bricks, size_t poolOffset = 0);

  int capacity() const { return Slots.capacity(); }
  /// The device memory the slots take, from poolOffset().
  size_t bytes() const { return static_cast<size_t>(Slots.capacity()) * Layout.bytes; }
  size_t poolOffset() const { return Offset; }
  size_t budgetBytes() const { return Budget; }
  const SlotLayout& layout() const { return Layout; }
  size_t residentBytes() const { return Slots.residentBytes(); }

  /// Starts a frame: uploads of at most `uploadLimit` bytes of bricks (0: no limit); a
  /// transfer function other than the last frame's makes every slot's visibility stale.
  void beginFrame(const VisibleCodes& visible, size_t uploadLimit);
  /// From now on this frame, uploads of at most `bytes` in all (0: no limit).
  void limitUploads(size_t bytes) { UploadLimit = bytes; }
  /// The device slot of a brick whose brick-cache copy is `hostSlot` (layout().bytes bytes),
  /// pinned for this frame: resident already (its visibility refreshed if stale), or queued for
  /// upload now when `forced` or within the frame's upload limit and a slot is free. nullopt:
  /// not on the device this frame.
  std::optional<int> use(const BrickKey& key, const uint8_t* hostSlot, bool forced = false);
  /// Stages the frame's queued uploads and hands them to the device, coarse bricks first.
  void finishUploads() { finishUploads({ this }); }
  /// The same for pools that share the device's pool memory and staging buffer, in one staging.
  static void finishUploads(const std::vector<DevicePool*>& pools);

  /// A table as rays read it this frame, uploaded only when its bytes changed since last time.
  const void* table(DeviceBackend::Table table, const void* data, size_t bytes);

  // This frame's figures.
  size_t bytesUploaded() const { return FrameBricks; }   ///< bricks and their visibility
  size_t tableBytesUploaded() const { return FrameTables; }
  size_t bricksUploaded() const { return FrameUploads; }
  /// Distinct bricks the frame drew, and of those the ones on the device already.
  size_t bricksUsed() const { return FrameHits + FrameUploads; }
  size_t bricksHit() const { return FrameHits; }

private:
  struct Upload
  {
    int level;
    const uint8_t* from;
    size_t poolOffset;
    size_t bytes;
  };

  DeviceBackend& Device;
  SlotLayout Layout;
  size_t Budget;
  size_t Offset;
  BrickPool Slots;
  /// Per slot, the transfer-function generation its visibility is for.
  std::vector<uint64_t> SlotGeneration;
  uint64_t Generation = 0;
  std::vector<uint32_t> VisibleBelow; ///< the generation's visible codes
  std::vector<Upload> Uploads;
  std::vector<std::vector<uint8_t>> Tables{ static_cast<size_t>(DeviceBackend::Table::Count) };
  std::vector<const void*> TablePointers = std::vector<const void*>(static_cast<size_t>(DeviceBackend::Table::Count));
  std::vector<bool> TableSet = std::vector<bool>(static_cast<size_t>(DeviceBackend::Table::Count), false);
  size_t UploadLimit = 0;
  size_t FrameBricks = 0;
  size_t FrameTables = 0;
  size_t FrameUploads = 0;
  size_t FrameHits = 0;
};

} // namespace svx
