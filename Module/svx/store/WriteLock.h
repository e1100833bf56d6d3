/**
 * @file WriteLock.h
 * @brief One writer per store: an exclusive advisory lock (flock) on the store file itself,
 * which SQLite's own locks (POSIX record locks) do not touch. A second conversion to the same
 * output refuses clearly instead of replacing or interleaving with the first.
 */
#pragma once

#include <string>

namespace svx
{

class WriteLock
{
public:
  /// Opens the file at path, creating it empty when absent, and locks it; throws StoreError
  /// when another writer holds it or the file cannot be opened.
  explicit WriteLock(const std::string& path);
  /// Unlocks; removes the file when this lock created it and it is still empty.
  ~WriteLock();
  WriteLock(const WriteLock&) = delete;
  WriteLock& operator=(const WriteLock&) = delete;

  /// Empties the locked file (a new store starts there); throws StoreError.
  void truncate();

private:
  std::string Path;
  int Fd = -1;
  bool Created = false;
};

} // namespace svx
