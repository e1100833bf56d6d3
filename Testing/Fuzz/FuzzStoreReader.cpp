// libFuzzer target: a file of any bytes opened as a store and read wholly (StoreReader.h): its
// check, every level its info lists, and every level's brick ranges. svx::StoreError is the reader's answer to
// a bad file; a crash, a sanitizer report or any other exception is a finding.
#include "svx/store/StoreReader.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
/// One file per process, so that fuzzers run side by side (-jobs, -fork) never share one.
const std::string& storePath()
{
  static const std::string path = []
  {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/svxFuzzStoreReader-" + std::to_string(::getpid()) + ".svx";
  }();
  return path;
}

/// The file and what SQLite may leave beside it.
void removeStore(const std::string& path)
{
  for (const char* suffix : { "", "-journal", "-wal", "-shm" })
  {
    std::remove((path + suffix).c_str());
  }
}

void readLevel(svx::StoreReader& reader, const svx::LevelSummary& level)
{
  if (level.representation == svx::Representation::Split)
  {
    reader.readSplitLevel(level.level);
  }
  else
  {
    reader.readValueLevel(level.representation, level.level);
  }
  reader.readBrickRanges(level.representation, level.level);
  // One brick alone, as the brick cache reads them.
  if (level.representation == svx::Representation::Split)
  {
    reader.readSplitBrick(level.level, svx::Dims(0));
  }
  else
  {
    reader.readValueBrick(level.representation, level.level, svx::Dims(0));
  }
}

/// Incomplete stores are read as they are (what the ReadIncomplete reader does), so that the
/// filling of missing bricks is fuzzed too; then every brick is checked.
void readStore(const std::string& path)
{
  svx::StoreReader reader(path, svx::StoreReader::Incomplete::ReadWhatIsThere);
  try
  {
    reader.check();
  }
  catch (const svx::StoreError&)
  {
  }
  for (const svx::LevelSummary& level : reader.info().levels)
  {
    try
    {
      readLevel(reader, level);
    }
    catch (const svx::StoreError&)
    {
      // a damaged level must not hide the others
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string& path = storePath();
  removeStore(path);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try
  {
    readStore(path);
  }
  catch (const svx::StoreError&)
  {
  }
  removeStore(path);
  return 0;
}
