// The SQLite store: exact round trips, resuming, and clear errors for files that are not good
// stores.
#include "SameVolumes.h"
#include "StoreBuild.h"

#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/store/BrickRecords.h"
#include "svx/store/Store.h"
#include "svx/store/StoreReader.h"
#include "svx/store/StoreSchema.h"
#include "svx/store/VolumeInfoJson.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
void expectSameVolumes(const svx::SplitVoxelVolume& a, const svx::SplitVoxelVolume& b)
{
  EXPECT_EQ(svx::test::cellDifference(a, b), "");
}

class StoreTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    Dir = fs::temp_directory_path() /
      ("svx-store-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(Dir);
    Scene = svx::makeShapesScene(Dims);
    Octree.brickSize = 8;
    Octree.baselines = true;
    Volume = svx::buildOctree(Scene.data(), Dims, svx::VolumeKind::Labels, Octree);
    Volume.info.spacing = glm::dvec3(0.5, 0.5, 1.5);
    Volume.info.origin = glm::dvec3(-3, 2, 7);
    Path = (Dir / "scene.svx").string();
    svx::writeStore(Path, Volume);
  }
  void TearDown() override { fs::remove_all(Dir); }

  void execute(const std::string& sql)
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(Path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }

  /// Changes the store as someone who knows the format would, checksums recomputed: what the
  /// readers' other checks must then catch.
  void forge(const std::string& sql)
  {
    execute(sql);
    svx::SqliteDatabase db(Path, svx::SqliteDatabase::Mode::Create);
    svx::SqliteTransaction transaction(db);
    svx::SqliteStatement rows = db.prepare(
      "SELECT representation, level, bx, by, bz, min_code, max_code, empty, uniform_code, split_voxels, "
      "COALESCE(LENGTH(data), -1) FROM bricks");
    svx::SqliteStatement update = db.prepare(
      "UPDATE bricks SET checksum = ? WHERE representation = ? AND level = ? AND bx = ? AND by = ? AND bz = ?");
    while (rows.step())
    {
      const svx::Representation r = svx::representationFromName(rows.text(0));
      const std::optional<int64_t> uniform = rows.isNull(8) ? std::nullopt : std::optional<int64_t>(rows.integer(8));
      const svx::Dims b(rows.integer(2), rows.integer(3), rows.integer(4));
      const int64_t sum = svx::store::brickChecksum(r, static_cast<int>(rows.integer(1)), b, rows.integer(5),
        rows.integer(6), rows.integer(7), uniform, rows.integer(9), rows.integer(10));
      update.bind(1, sum).bind(2, rows.text(0)).bind(3, rows.integer(1)).bind(4, b.x).bind(5, b.y).bind(6, b.z).run();
    }
    svx::store::sealMeta(db);
    transaction.commit();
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

  const svx::Dims Dims{ 40, 36, 20 };
  std::vector<uint8_t> Scene;
  svx::OctreeOptions Octree;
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
  expectSameVolumes(Volume, back);
}

TEST_F(StoreTest, EachBrickReadAloneIsItsPartOfTheLevel)
{
  svx::StoreReader reader(Path);
  size_t bricks = 0;
  for (const svx::LevelSummary& level : reader.info().levels)
  {
    const svx::Dims grid = svx::blockGridDims(level.dims, reader.info().brickSize);
    const bool split = level.representation == svx::Representation::Split;
    const svx::SplitVoxelLevel whole = split ? reader.readSplitLevel(level.level) : svx::SplitVoxelLevel{};
    const svx::ValueLevel values = split ? svx::ValueLevel{} : reader.readValueLevel(level.representation, level.level);
    for (int bz = 0; bz < grid.z; ++bz)
      for (int by = 0; by < grid.y; ++by)
        for (int bx = 0; bx < grid.x; ++bx, ++bricks)
        {
          const svx::Dims b(bx, by, bz);
          const svx::BrickBox box = svx::brickBox(level.dims, reader.info().brickSize, b);
          const std::vector<svx::SplitVoxel> cells = split ? reader.readSplitBrick(level.level, b)
                                                           : std::vector<svx::SplitVoxel>{};
          const std::vector<uint16_t> codes =
            split ? std::vector<uint16_t>{} : reader.readValueBrick(level.representation, level.level, b);
          ASSERT_EQ(split ? cells.size() : codes.size(), box.count());
          size_t i = 0;
          for (int z = box.lo.z; z < box.hi.z; ++z)
            for (int y = box.lo.y; y < box.hi.y; ++y)
              for (int x = box.lo.x; x < box.hi.x; ++x, ++i)
              {
                const size_t at = svx::linearIndex(level.dims, x, y, z);
                if (split)
                {
                  const svx::SplitVoxel &u = cells[i], &v = whole.voxels[at];
                  ASSERT_TRUE(u.plane == v.plane && u.front == v.front && u.back == v.back);
                }
                else
                {
                  ASSERT_EQ(codes[i], values.codes[at]);
                }
              }
        }
    EXPECT_THROW(split ? (void)reader.readSplitBrick(level.level, grid)
                       : (void)reader.readValueBrick(level.representation, level.level, grid),
      svx::StoreError);
  }
  EXPECT_GT(bricks, 30u);
  execute("DELETE FROM bricks WHERE representation = 'split' AND level = 1 AND bx = 0 AND by = 0 AND bz = 0");
  EXPECT_THROW(svx::StoreReader(Path).readSplitBrick(1, svx::Dims(0)), svx::StoreError);
}

TEST_F(StoreTest, InfoCountsBricksAndSplitVoxels)
{
  const svx::StoreInfo info = svx::readStoreInfo(Path);
  EXPECT_TRUE(info.complete);
  EXPECT_TRUE(info.baselines);
  // Split levels 1 to 3 (3: 5 x 5 x 3 cells fit one brick of 8), pyramids 0 to 3.
  ASSERT_EQ(info.levels.size(), 3u + 4u + 4u);
  for (const svx::LevelSummary& level : info.levels)
  {
    EXPECT_EQ(level.dims, svx::levelDims(Dims, level.level));
    EXPECT_EQ(level.bricks, svx::voxelCount(svx::blockGridDims(level.dims, 8)));
    EXPECT_LE(level.emptyBricks, level.uniformBricks);
  }
  const svx::LevelSummary* first = info.find(svx::Representation::Split, 1);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->dims, svx::Dims(20, 18, 10));
  EXPECT_EQ(first->splitVoxels, Volume.levels[0].splitCount());
  EXPECT_GT(first->uniformBricks, 0u) << "the scene's empty corners make uniform bricks";
  EXPECT_GT(first->emptyBricks, 0u);
  EXPECT_EQ(info.find(svx::Representation::Nearest, 0)->splitVoxels, 0u);
  EXPECT_EQ(info.fileBytes, fs::file_size(Path));
}

TEST_F(StoreTest, UniformRegionGivesUniformBricks)
{
  // Label 3 fills z < 32 of a 48^3 volume, a ball the rest: with bricks of 4 cells, every brick
  // whose cells (and the fit's reach around them) lie in z < 32 must be stored as one value.
  const svx::Dims dims(48);
  std::vector<uint8_t> labels(svx::voxelCount(dims));
  for (int z = 0; z < 48; ++z)
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x)
        labels[svx::linearIndex(dims, x, y, z)] =
          z < 32 ? 3 : (glm::length(glm::vec3(x, y, z) - glm::vec3(24, 24, 40)) < 6 ? 7 : 1);
  svx::OctreeOptions octree;
  octree.brickSize = 4;
  octree.baselines = true;
  const std::string path = (Dir / "slab.svx").string();
  svx::test::buildStore(path, labels, dims, svx::VolumeKind::Labels, octree);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* query = nullptr;
  ASSERT_EQ(
    sqlite3_prepare_v2(db, "SELECT representation, level, bz, uniform_code IS NOT NULL, min_code, max_code FROM bricks",
      -1, &query, nullptr),
    SQLITE_OK);
  int inside = 0, uniformInside = 0;
  const uint16_t three = svx::ValueCodec::forLabels({ 1, 3, 7 }).encode(3);
  while (sqlite3_step(query) == SQLITE_ROW)
  {
    const int level = sqlite3_column_int(query, 1);
    const int edge = 1 << level;
    // The brick's cells and the two cells of the level below around them (the fit's window).
    const int lastVoxel = (sqlite3_column_int(query, 2) + 1) * 4 * edge + 2 * std::max(1, edge / 2);
    if (lastVoxel <= 32)
    {
      ++inside;
      uniformInside += sqlite3_column_int(query, 3);
      EXPECT_EQ(sqlite3_column_int(query, 4), three);
      EXPECT_EQ(sqlite3_column_int(query, 5), three);
    }
  }
  sqlite3_finalize(query);
  sqlite3_close(db);
  EXPECT_GT(inside, 10);
  EXPECT_EQ(uniformInside, inside);
}

TEST_F(StoreTest, StreamedBuildEqualsTheInMemoryOne)
{
  const std::string streamed = (Dir / "streamed.svx").string();
  EXPECT_EQ(
    svx::test::buildStore(streamed, Scene, Dims, svx::VolumeKind::Labels, Octree), svx::StoreWriter::State::New);
  svx::SplitVoxelVolume memory = Volume;
  expectSameVolumes(memory, svx::readStore(streamed));
  EXPECT_EQ(
    svx::test::buildStore(streamed, Scene, Dims, svx::VolumeKind::Labels, Octree), svx::StoreWriter::State::UpToDate);
}

TEST_F(StoreTest, CancelledBuildsResumeToTheSameResult)
{
  const std::string path = (Dir / "resumed.svx").string();
  // Stop after k progress reports, for growing k, until a build gets through.
  int attempts = 0;
  for (int stopAfter = 1;; stopAfter += 3, ++attempts)
  {
    int reports = 0;
    svx::TaskOptions options;
    options.progress = [&](double) { return ++reports < stopAfter; };
    try
    {
      svx::test::buildStore(path, Scene, Dims, svx::VolumeKind::Labels, Octree, options);
      break;
    }
    catch (const svx::Cancelled&)
    {
      const svx::StoreInfo info = svx::readStoreInfo(path);
      ASSERT_FALSE(info.complete);
      EXPECT_THROW(svx::readStore(path), svx::StoreError);
    }
  }
  EXPECT_GT(attempts, 3) << "the build should have been interrupted several times";
  expectSameVolumes(Volume, svx::readStore(path));
}

TEST_F(StoreTest, FinishedStoresKeepNoLabelStatistics)
{
  // A direct coarse fit keeps label statistics in the store while it builds; the finished file
  // has neither them nor the pages they took.
  ASSERT_EQ(Octree.fit.coarseFit, svx::CoarseFit::Direct);
  const std::string path = (Dir / "direct.svx").string();
  svx::test::buildStore(path, Scene, Dims, svx::VolumeKind::Labels, Octree);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  const auto count = [&](const char* sql)
  {
    sqlite3_stmt* query = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &query, nullptr), SQLITE_OK);
    EXPECT_EQ(sqlite3_step(query), SQLITE_ROW);
    const int64_t n = sqlite3_column_int64(query, 0);
    sqlite3_finalize(query);
    return n;
  };
  EXPECT_EQ(count("SELECT COUNT(*) FROM sqlite_master WHERE name = 'label_statistics'"), 0);
  EXPECT_EQ(count("PRAGMA freelist_count"), 0);
  sqlite3_close(db);
  EXPECT_EQ(svx::readStoreInfo(path).volume.fit.coarseFit, svx::CoarseFit::Direct);
}

TEST_F(StoreTest, OtherSettingsReplaceTheStore)
{
  svx::OctreeOptions other = Octree;
  other.fit.overlap = 1;
  EXPECT_EQ(svx::test::buildStore(Path, Scene, Dims, svx::VolumeKind::Labels, other), svx::StoreWriter::State::New);
  EXPECT_EQ(svx::readStoreInfo(Path).volume.fit.overlap, 1);
  other.fit.coarseFit = svx::CoarseFit::Hierarchy;
  EXPECT_EQ(svx::test::buildStore(Path, Scene, Dims, svx::VolumeKind::Labels, other), svx::StoreWriter::State::New);
  EXPECT_EQ(svx::readStoreInfo(Path).volume.fit.coarseFit, svx::CoarseFit::Hierarchy);
}

TEST_F(StoreTest, WriterNeverTouchesAFileThatIsNotAStore)
{
  const std::string notes = (Dir / "notes.txt").string();
  std::ofstream(notes) << "keep me";
  EXPECT_THROW(svx::test::buildStore(notes, Scene, Dims, svx::VolumeKind::Labels, Octree), svx::StoreError);
  std::ifstream in(notes);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "keep me");
  fs::remove(Path);
  execute("CREATE TABLE photos(id INTEGER)");
  EXPECT_THROW(svx::test::buildStore(Path, Scene, Dims, svx::VolumeKind::Labels, Octree), svx::StoreError);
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
  expectError("is damaged (its checksum does not match)");
  forge("UPDATE bricks SET data = zeroblob(40) WHERE data IS NOT NULL");
  expectError("corrupted");
}

TEST_F(StoreTest, ChangedStatisticsAreDamage)
{
  execute("UPDATE bricks SET max_code = max_code + 1 WHERE bx = 1 AND by = 0 AND bz = 0 AND level = 1");
  expectError("split brick (level 1; 1, 0, 0) is damaged");
}

TEST_F(StoreTest, ChangedMetadataIsDamage)
{
  execute("UPDATE meta SET value = '4' WHERE key = 'brick_size'");
  expectError("metadata is damaged");
  execute("UPDATE levels SET dim_x = 3 WHERE level = 1");
  expectError("metadata is damaged");
}

TEST_F(StoreTest, ForgedGeometryIsRefused)
{
  for (const char* forged : { R"("spacing":[0.0,0.5,1.5])", R"("spacing":[-0.5,0.5,1.5])" })
  {
    SetUp(); // a fresh store each time
    forge(std::string("UPDATE meta SET value = replace(value, '\"spacing\":[0.5,0.5,1.5]', '") + forged +
      "') WHERE key = 'volume'");
    expectError("spacing must be finite and positive");
  }
}

TEST_F(StoreTest, OutOfRangeCode)
{
  forge("UPDATE bricks SET uniform_code = 999 WHERE uniform_code IS NOT NULL");
  expectError("out-of-range value code");
}

TEST_F(StoreTest, MissingBrick)
{
  execute("DELETE FROM bricks WHERE representation = 'split' AND bx = 1 AND by = 1 AND bz = 0");
  expectError("missing bricks");
}

TEST_F(StoreTest, BrickBombIsRefused)
{
  // 4096 uniform brick rows of 256^3 cells, a few kilobytes, claiming a 4096^3 level (512 GiB
  // decoded): the reader must refuse before it allocates.
  forge(R"sql(
    UPDATE meta SET value = '256' WHERE key = 'brick_size';
    UPDATE meta SET value = replace(value, '"dims":[40,36,20]', '"dims":[8192,8192,8192]') WHERE key = 'volume';
    DELETE FROM levels; DELETE FROM bricks;
    INSERT INTO levels VALUES ('split', 1, 4096, 4096, 4096);
    WITH RECURSIVE i(n) AS (SELECT 0 UNION ALL SELECT n + 1 FROM i WHERE n < 4095)
      INSERT INTO bricks SELECT 'split', 1, n % 16, (n / 16) % 16, n / 256, 0, 0, 1, 0, 0, NULL, 0 FROM i;
  )sql");
  EXPECT_LT(fs::file_size(Path), 1u << 20);
  EXPECT_TRUE(svx::readStoreInfo(Path).complete);
  expectError("more than this machine's");
}

TEST_F(StoreTest, Incomplete)
{
  forge("UPDATE meta SET value = '0' WHERE key = 'complete'");
  expectError("incomplete");
  EXPECT_FALSE(svx::readStoreInfo(Path).complete);
}

TEST_F(StoreTest, OtherSqliteDatabase)
{
  fs::remove(Path);
  execute("CREATE TABLE photos(id INTEGER)");
  expectError("not a split-voxel store");
}

TEST(StoreMetadata, TheIntensityValueIsKeptAndOlderStoresKeptMedians)
{
  const svx::Dims dims(24, 20, 16);
  std::vector<uint8_t> values(svx::voxelCount(dims));
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = static_cast<uint8_t>((i * 37) % 200);
  svx::OctreeOptions options;
  options.fit.intensityValue = svx::IntensityValue::Median;
  const svx::SplitVoxelVolume volume = svx::buildOctree(values.data(), dims, svx::VolumeKind::Intensity, options);
  EXPECT_EQ(volume.info.fit.intensityValue, svx::IntensityValue::Median);
  svx::VolumeInfo info = volume.info;
  info.fit.intensityValue = svx::IntensityValue::Mean;
  std::string meta = svx::volumeInfoToJson(info);
  const std::string entry = "\"intensity_value\":\"mean\",";
  ASSERT_NE(meta.find(entry), std::string::npos) << meta;
  EXPECT_EQ(svx::volumeInfoFromJson(meta).fit.intensityValue, svx::IntensityValue::Mean);
  // Metadata written before the choice existed describes medians.
  meta.erase(meta.find(entry), entry.size());
  EXPECT_EQ(svx::volumeInfoFromJson(meta).fit.intensityValue, svx::IntensityValue::Median);
}

TEST(StoreMetadata, ThePlanePlacementIsKeptAndOlderStoresPlacedByBarycentres)
{
  svx::VolumeInfo info;
  info.dims = svx::Dims(8);
  EXPECT_EQ(info.fit.planePlacement, svx::PlanePlacement::Volume);
  std::string meta = svx::volumeInfoToJson(info);
  const std::string entry = "\"plane_placement\":\"volume\",";
  ASSERT_NE(meta.find(entry), std::string::npos) << meta;
  EXPECT_EQ(svx::volumeInfoFromJson(meta).fit.planePlacement, svx::PlanePlacement::Volume);
  info.fit.planePlacement = svx::PlanePlacement::Barycentres;
  EXPECT_EQ(svx::volumeInfoFromJson(svx::volumeInfoToJson(info)).fit.planePlacement, svx::PlanePlacement::Barycentres);
  // Metadata written before the choice existed describes the paper's placement.
  meta.erase(meta.find(entry), entry.size());
  EXPECT_EQ(svx::volumeInfoFromJson(meta).fit.planePlacement, svx::PlanePlacement::Barycentres);
  EXPECT_THROW(svx::planePlacementFromName("middle"), std::invalid_argument);
}
