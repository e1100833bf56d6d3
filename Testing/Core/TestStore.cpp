// The SQLite store: an exact round trip, and clear errors for files that are not good stores.
#include "svx/Conversion.h"
#include "svx/Phantoms.h"
#include "svx/Store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
class StoreTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    Dir = fs::temp_directory_path() /
      ("svx-store-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(Dir);
    const svx::Dims dims(40, 36, 20);
    const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
    Volume = svx::convertVolume(scene.data(), dims, svx::VolumeKind::Labels, {});
    Volume.info.spacing = glm::dvec3(0.5, 0.5, 1.5);
    Volume.info.origin = glm::dvec3(-3, 2, 7);
    Path = (Dir / "scene.svx").string();
    svx::writeStore(Path, Volume, 8);
  }
  void TearDown() override { fs::remove_all(Dir); }

  void execute(const std::string& sql)
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(Path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }

  void expectError(const std::string& fragment)
  {
    try
    {
      svx::readStore(Path);
      FAIL() << "expected an error containing '" << fragment << "'";
    }
    catch (const svx::StoreError& e)
    {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  fs::path Dir;
  std::string Path;
  svx::SplitVoxelVolume Volume;
};
} // namespace

TEST_F(StoreTest, RoundTripIsIdentical)
{
  const svx::SplitVoxelVolume back = svx::readStore(Path);
  EXPECT_EQ(back.info.dims, Volume.info.dims);
  EXPECT_EQ(back.info.spacing, Volume.info.spacing);
  EXPECT_EQ(back.info.origin, Volume.info.origin);
  EXPECT_TRUE(back.info.codec == Volume.info.codec);
  EXPECT_EQ(back.info.fit.blockSize, Volume.info.fit.blockSize);
  ASSERT_EQ(back.levels.size(), 1u);
  const auto& a = Volume.levels[0].voxels;
  const auto& b = back.levels[0].voxels;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
  {
    ASSERT_TRUE(a[i].plane == b[i].plane && a[i].front == b[i].front && a[i].back == b[i].back) << i;
  }
}

TEST_F(StoreTest, InfoCountsBricksAndSplitVoxels)
{
  const svx::StoreInfo info = svx::readStoreInfo(Path);
  EXPECT_TRUE(info.complete);
  ASSERT_EQ(info.levels.size(), 1u);
  const svx::StoreLevelInfo& level = info.levels[0];
  EXPECT_EQ(level.dims, svx::Dims(20, 18, 10));
  EXPECT_EQ(level.bricks, 3u * 3u * 2u);
  EXPECT_EQ(level.splitVoxels, Volume.levels[0].splitCount());
  EXPECT_GT(level.uniformBricks, 0u) << "the scene's empty corners make uniform bricks";
  EXPECT_LT(level.uniformBricks, level.bricks);
  EXPECT_EQ(info.fileBytes, fs::file_size(Path));
}

TEST_F(StoreTest, NotSqliteAtAll)
{
  std::ofstream(Path, std::ios::trunc) << "this is a text file, not a store\n";
  expectError("not an SQLite file");
}

TEST_F(StoreTest, MissingFile)
{
  fs::remove(Path);
  expectError("no such file");
}

TEST_F(StoreTest, Truncated)
{
  fs::resize_file(Path, fs::file_size(Path) / 2);
  try
  {
    svx::readStore(Path);
    FAIL() << "a truncated store must not read";
  }
  catch (const svx::StoreError& e)
  {
    EXPECT_NE(std::string(e.what()).find(Path), std::string::npos) << "the message names the file: " << e.what();
  }
}

TEST_F(StoreTest, WrongSchemaVersion)
{
  execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'");
  expectError("schema version 99 is not supported");
}

TEST_F(StoreTest, CorruptedBlob)
{
  execute("UPDATE bricks SET data = zeroblob(40) WHERE data IS NOT NULL");
  expectError("corrupted");
}

TEST_F(StoreTest, OutOfRangeCode)
{
  execute("UPDATE bricks SET uniform_code = 999 WHERE uniform_code IS NOT NULL");
  expectError("out-of-range value code");
}

TEST_F(StoreTest, MissingBrick)
{
  execute("DELETE FROM bricks WHERE bx = 1 AND by = 1 AND bz = 1");
  expectError("missing bricks");
}

TEST_F(StoreTest, Incomplete)
{
  execute("UPDATE meta SET value = '0' WHERE key = 'complete'");
  expectError("incomplete");
  EXPECT_FALSE(svx::readStoreInfo(Path).complete);
}

TEST_F(StoreTest, OtherSqliteDatabase)
{
  fs::remove(Path);
  execute("CREATE TABLE photos(id INTEGER)");
  expectError("not a split-voxel store");
}
