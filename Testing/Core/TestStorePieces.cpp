// A store converted in pieces and merged: the serial store brick for brick, resumable, and
// refusing pieces that are missing, unfinished or of another conversion.
#include "StoreBuild.h"

#include "svx/input/Phantoms.h"
#include "svx/store/Store.h"
#include "svx/store/StorePieces.h"
#include "svx/store/StoreReader.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <tuple>

namespace fs = std::filesystem;

namespace
{
/// Every row of a table of the store as text (blobs in hex), in key order.
std::vector<std::string> tableRows(const std::string& path, const std::string& select)
{
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, select.c_str(), -1, &statement, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  std::vector<std::string> rows;
  while (statement && sqlite3_step(statement) == SQLITE_ROW)
  {
    std::string row;
    for (int c = 0; c < sqlite3_column_count(statement); ++c)
    {
      const unsigned char* text = sqlite3_column_text(statement, c);
      row += (text ? reinterpret_cast<const char*>(text) : "NULL") + std::string("|");
    }
    rows.push_back(row);
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return rows;
}

std::vector<std::string> bricks(const std::string& path)
{
  return tableRows(path,
    "SELECT representation, level, bx, by, bz, min_code, max_code, empty, uniform_code, split_voxels, hex(data), "
    "checksum FROM bricks ORDER BY representation, level, bx, by, bz");
}

std::vector<std::string> description(const std::string& path)
{
  std::vector<std::string> rows = tableRows(path, "SELECT * FROM levels ORDER BY representation, level");
  for (const std::string& key : { "volume", "input", "complete", "brick_size", "baselines", "progress" })
  {
    const std::vector<std::string> value =
      tableRows(path, "SELECT key, value FROM meta WHERE key = '" + std::string(key) + "'");
    rows.insert(rows.end(), value.begin(), value.end());
  }
  return rows;
}

class StorePieces : public ::testing::Test
{
protected:
  void SetUp() override
  {
    Dir = fs::temp_directory_path() /
      ("svx-pieces-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(Dir);
    Octree.brickSize = 8;
    Labels = svx::makeShapesScene(Dims);
    Serial = (Dir / "serial.svx").string();
    Merged = (Dir / "merged.svx").string();
  }
  void TearDown() override { fs::remove_all(Dir); }

  void buildPieces(const std::vector<uint8_t>& values, svx::VolumeKind kind, int pieces)
  {
    for (int i = 0; i < pieces; ++i)
    {
      svx::test::buildStore(Merged, values, Dims, kind, Octree, {}, i, pieces);
    }
  }

  void expectSerial(const std::vector<uint8_t>& values, svx::VolumeKind kind)
  {
    svx::test::buildStore(Serial, values, Dims, kind, Octree);
    const std::vector<std::string> expected = bricks(Serial);
    ASSERT_GT(expected.size(), 20u);
    EXPECT_EQ(bricks(Merged), expected);
    EXPECT_EQ(description(Merged), description(Serial));
    EXPECT_EQ(svx::StoreReader(Merged).check(), expected.size());
  }

  /// First-level slabs: 70 / 2 = 35 cell rows in bricks of 8.
  const svx::Dims Dims{ 40, 36, 70 };
  static constexpr int Slabs = 5;
  svx::OctreeOptions Octree;
  std::vector<uint8_t> Labels;
  fs::path Dir;
  std::string Serial;
  std::string Merged;
};

class MergedPieces
  : public StorePieces
  , public ::testing::WithParamInterface<std::tuple<svx::VolumeKind, svx::CoarseFit, bool, int, bool>>
{
};
} // namespace

TEST(StorePieceSlabs, RunsOfSlabsInOrderCoverEveryOneOnce)
{
  for (int slabs : { 1, 5, 64, 1000 })
  {
    for (int pieces : { 1, 2, 3, 7, 64 })
    {
      int next = 0;
      for (int i = 0; i < pieces; ++i)
      {
        const auto [begin, end] = svx::pieceSlabs(slabs, i, pieces);
        EXPECT_EQ(begin, next);
        EXPECT_LE(end - begin, (slabs + pieces - 1) / pieces);
        EXPECT_GE(end - begin, slabs / pieces);
        next = end;
      }
      EXPECT_EQ(next, slabs);
    }
  }
}

TEST_P(MergedPieces, AreTheSerialStoreBrickForBrick)
{
  const auto [kind, coarseFit, baselines, pieces, together] = GetParam();
  Octree.fit.coarseFit = coarseFit;
  Octree.baselines = baselines;
  const std::vector<uint8_t> values = kind == svx::VolumeKind::Labels ? Labels : svx::makeSheppLogan(Dims);
  if (together)
  {
    svx::test::buildPiecesTogether(Merged, values, Dims, kind, Octree, pieces);
    // Each piece made its rows of the levels up to the last that has a row for each.
    const svx::StoreInfo piece = svx::readStoreInfo(svx::storePiecePath(Merged, pieces - 1, pieces));
    EXPECT_EQ(piece.progress.rows(2), 3);
    EXPECT_EQ(piece.progress.rows(3), pieces == 2 ? 2 : 0);
    EXPECT_EQ(piece.progress.rows(4), 0);
  }
  else
  {
    buildPieces(values, kind, pieces);
  }
  EXPECT_EQ(svx::mergeStorePieces(Merged, pieces), "merged");
  for (int i = 0; i < pieces; ++i)
  {
    EXPECT_FALSE(fs::exists(svx::storePiecePath(Merged, i, pieces)));
  }
  expectSerial(values, kind);
  EXPECT_EQ(svx::mergeStorePieces(Merged, pieces), "up to date");
}

INSTANTIATE_TEST_SUITE_P(LabelsAndIntensities, MergedPieces,
  ::testing::Values(std::make_tuple(svx::VolumeKind::Labels, svx::CoarseFit::Direct, false, 2, false),
    std::make_tuple(svx::VolumeKind::Labels, svx::CoarseFit::Direct, true, 3, false),
    std::make_tuple(svx::VolumeKind::Labels, svx::CoarseFit::Hierarchy, false, 2, false),
    std::make_tuple(svx::VolumeKind::Intensity, svx::CoarseFit::Hierarchy, true, 2, false),
    // More pieces than slabs: some are empty.
    std::make_tuple(svx::VolumeKind::Intensity, svx::CoarseFit::Hierarchy, false, 7, false),
    // Ranks together also make coarser levels, each its rows, from each other's.
    std::make_tuple(svx::VolumeKind::Labels, svx::CoarseFit::Direct, true, 2, true),
    std::make_tuple(svx::VolumeKind::Labels, svx::CoarseFit::Direct, false, 3, true),
    std::make_tuple(svx::VolumeKind::Intensity, svx::CoarseFit::Hierarchy, true, 2, true),
    std::make_tuple(svx::VolumeKind::Intensity, svx::CoarseFit::Hierarchy, false, 3, true)));

TEST_F(StorePieces, APieceOrAMergeStoppedPartWayResumesToTheSerialStore)
{
  Octree.baselines = true;
  // Piece 1 of 2 stops after its first slab; run again, it goes on from there.
  svx::test::buildStore(Merged, Labels, Dims, svx::VolumeKind::Labels, Octree, {}, 0, 2);
  svx::TaskOptions stopAfterOne; // its progress: 1/3 a slab
  stopAfterOne.progress = [](double fraction) { return fraction < 0.4; };
  EXPECT_THROW(svx::test::buildStore(Merged, Labels, Dims, svx::VolumeKind::Labels, Octree, stopAfterOne, 1, 2),
    svx::Cancelled);
  try
  {
    svx::mergeStorePieces(Merged, 2);
    FAIL() << "merged an unfinished piece";
  }
  catch (const svx::StoreError& e)
  {
    EXPECT_NE(std::string(e.what()).find("piece 1 of 2 is unfinished (1 of its 3 slabs)"), std::string::npos)
      << e.what();
  }
  EXPECT_FALSE(fs::exists(Merged));
  EXPECT_EQ(svx::test::buildStore(Merged, Labels, Dims, svx::VolumeKind::Labels, Octree, {}, 1, 2),
    svx::StoreWriter::State::Resumable);
  // The merge stops in the coarser levels, then resumes.
  svx::TaskOptions stopLate; // the coarser levels: from 0.875 on
  stopLate.progress = [](double fraction) { return fraction < 0.95; };
  EXPECT_THROW(svx::mergeStorePieces(Merged, 2, stopLate), svx::Cancelled);
  EXPECT_FALSE(svx::readStoreInfo(Merged).complete);
  EXPECT_TRUE(fs::exists(svx::storePiecePath(Merged, 1, 2)));
  EXPECT_EQ(svx::mergeStorePieces(Merged, 2), "resumed");
  expectSerial(Labels, svx::VolumeKind::Labels);
}

TEST_F(StorePieces, AMissingOrForeignPieceIsRefusedAndEveryPieceLeftAsItWas)
{
  const auto expectRefused = [&](int pieces, const std::string& fragment)
  {
    try
    {
      svx::mergeStorePieces(Merged, pieces);
      FAIL() << "expected an error containing '" << fragment << "'";
    }
    catch (const svx::StoreError& e)
    {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(Merged));
  };
  svx::test::buildStore(Merged, Labels, Dims, svx::VolumeKind::Labels, Octree, {}, 0, 2);
  expectRefused(2, "piece 1 of 2 of " + Merged + " is missing: convert it first");
  // Piece 1 of another split, or of another volume, is not this conversion's.
  svx::test::buildStore(Merged, Labels, Dims, svx::VolumeKind::Labels, Octree, {}, 1, 3);
  fs::rename(svx::storePiecePath(Merged, 1, 3), svx::storePiecePath(Merged, 1, 2));
  expectRefused(2, "is not piece 1 of 2 of a conversion");
  svx::test::buildStore(Merged, svx::makeSheppLogan(Dims), Dims, svx::VolumeKind::Intensity, Octree, {}, 1, 2);
  const std::vector<std::string> before = bricks(svx::storePiecePath(Merged, 1, 2));
  expectRefused(2, "is not of the same conversion as");
  EXPECT_EQ(bricks(svx::storePiecePath(Merged, 1, 2)), before);
  EXPECT_EQ(bricks(svx::storePiecePath(Merged, 0, 2)).size() > 0, true);
}
