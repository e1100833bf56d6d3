// Damaged stores: every bit flip and every truncation gives either an error naming the file or
// exactly the store's content, never something else.
#include "SameVolumes.h"

#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/store/Store.h"
#include "svx/store/StoreReader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
std::vector<char> readBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const std::string& path, const std::vector<char>& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

bool sameVolumes(const svx::SplitVoxelVolume& a, const svx::SplitVoxelVolume& b)
{
  return a.info.dims == b.info.dims && a.info.spacing == b.info.spacing && a.info.origin == b.info.origin &&
    a.brickSize == b.brickSize && a.info.codec.codeCount() == b.info.codec.codeCount() &&
    svx::test::cellDifference(a, b).empty();
}

class StoreIntegrity : public ::testing::Test
{
protected:
  void SetUp() override
  {
    Dir = fs::temp_directory_path() / ("svx-integrity-" + std::to_string(::getpid()));
    fs::create_directories(Dir);
    const svx::Dims dims(24, 20, 12);
    const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
    svx::OctreeOptions octree;
    octree.brickSize = 4;
    octree.baselines = true;
    Original = svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, octree);
    Source = (Dir / "good.svx").string();
    Path = (Dir / "damaged.svx").string();
    svx::writeStore(Source, Original);
    Bytes = readBytes(Source);
  }
  void TearDown() override { fs::remove_all(Dir); }

  /// Reads the damaged copy wholly and checks every brick: true when it gave the original
  /// content, false when it refused with a StoreError naming the file. Anything else fails.
  bool readsIntact(const std::vector<char>& bytes, const std::string& what)
  {
    for (const char* suffix : { "-journal", "-wal", "-shm" })
    {
      fs::remove(Path + suffix);
    }
    writeBytes(Path, bytes);
    try
    {
      svx::StoreReader reader(Path);
      reader.check();
      const svx::SplitVoxelVolume read = svx::readStore(Path);
      EXPECT_TRUE(sameVolumes(read, Original)) << what << " read as different content, without an error";
      return true;
    }
    catch (const svx::StoreError& e)
    {
      EXPECT_NE(std::string(e.what()).find(Path), std::string::npos) << what << ": " << e.what();
      return false;
    }
  }

  fs::path Dir;
  std::string Source;
  std::string Path;
  std::vector<char> Bytes;
  svx::SplitVoxelVolume Original;
};
} // namespace

TEST_F(StoreIntegrity, TheUndamagedCopyReads)
{
  EXPECT_TRUE(readsIntact(Bytes, "the undamaged copy"));
}

TEST_F(StoreIntegrity, BitFlipsAnywhereAreErrorsOrHarmless)
{
  // Every byte of the SQLite header, then bytes spread over the whole file (a stride prime to
  // the page size), each with one of its bits flipped.
  std::vector<size_t> offsets;
  for (size_t i = 0; i < 100; ++i)
  {
    offsets.push_back(i);
  }
  for (size_t i = 100; i < Bytes.size(); i += 61)
  {
    offsets.push_back(i);
  }
  int refused = 0;
  for (size_t n = 0; n < offsets.size(); ++n)
  {
    std::vector<char> damaged = Bytes;
    damaged[offsets[n]] = static_cast<char>(damaged[offsets[n]] ^ (1 << (n % 8)));
    refused += readsIntact(damaged, "bit " + std::to_string(n % 8) + " of byte " + std::to_string(offsets[n])) ? 0 : 1;
  }
  // Most flips land in data that matters (the file has little free space); some are harmless.
  EXPECT_GT(refused, static_cast<int>(offsets.size() / 4)) << "of " << offsets.size() << " flips";
  std::cout << "[ INFO     ] " << offsets.size() << " bit flips in a " << Bytes.size() << "-byte store: " << refused
            << " refused, " << offsets.size() - refused << " harmless\n";
}

TEST_F(StoreIntegrity, TruncationsAnywhereAreErrors)
{
  int truncations = 0;
  for (size_t length = 0; length < Bytes.size(); length += length < 200 ? 13 : 509)
  {
    const std::vector<char> cut(Bytes.begin(), Bytes.begin() + static_cast<std::ptrdiff_t>(length));
    EXPECT_FALSE(readsIntact(cut, "the first " + std::to_string(length) + " bytes"))
      << "a store cut to " << length << " of " << Bytes.size() << " bytes read without an error";
    ++truncations;
  }
  EXPECT_GT(truncations, 20);
}

TEST_F(StoreIntegrity, CheckNamesTheDamagedBrick)
{
  // One byte in the middle of a brick's zstd frame, changed through SQLite so that the file
  // stays well-formed and the row's length, so its checksum, stays the same.
  {
    svx::SqliteDatabase db(Source, svx::SqliteDatabase::Mode::Create);
    const std::string where = " WHERE representation = 'split' AND level = 1 AND bx = 1 AND by = 1 AND bz = 0";
    svx::SqliteStatement query = db.prepare("SELECT data FROM bricks" + where);
    ASSERT_TRUE(query.step());
    std::vector<uint8_t> data = query.blob(0);
    ASSERT_GT(data.size(), 16u) << "the brick must hold data, not one value";
    data[data.size() / 2] ^= 0x10;
    db.prepare("UPDATE bricks SET data = ?" + where).bind(1, data).run();
  }
  try
  {
    svx::StoreReader(Source).check();
    FAIL() << "a damaged brick passed the check";
  }
  catch (const svx::StoreError& e)
  {
    EXPECT_NE(std::string(e.what()).find("split brick (level 1; 1, 1, 0)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("corrupted"), std::string::npos) << e.what();
  }
}
