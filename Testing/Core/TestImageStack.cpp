// Image stacks through OpenImageIO: a volume written as TIFF or PNG slices and read back (by
// pattern or by folder, whole or a box at a time) is the volume that was written, in every
// pixel type; slices sort by their numbers; gaps, odd slices, colour images and mixed folders
// are clear errors.
#include "svx/imageio/ImageStack.h"

#include <OpenImageIO/imageio.h>

#include "SameVolumes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace
{
namespace fs = std::filesystem;
using svx::ScalarType;
using svx::imageio::ImageStackError;
using svx::imageio::ImageStackReader;

fs::path scratch(const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / ("svx_stack_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

template<class T>
std::vector<T> randomVolume(const svx::Dims& d)
{
  std::mt19937 rng(11);
  std::vector<T> v(svx::voxelCount(d));
  for (T& x : v)
  {
    if constexpr (std::is_floating_point_v<T>)
    {
      x = T(std::uniform_real_distribution<double>(-1e4, 1e4)(rng));
    }
    else
    {
      x =
        T(std::uniform_int_distribution<long long>(std::numeric_limits<T>::min(), std::numeric_limits<T>::max())(rng));
    }
  }
  return v;
}

template<class T>
void expectRoundTrip(const std::string& ext)
{
  const svx::Dims d(23, 17, 9);
  const std::vector<T> values = randomVolume<T>(d);
  const fs::path dir = scratch(std::string(svx::scalarTypeName(svx::scalarTypeOf<T>())) + ext);
  svx::imageio::writeImageStack((dir / ("s_%03d" + ext)).string(), d, svx::scalarTypeOf<T>(), values.data());
  EXPECT_TRUE(fs::exists(dir / ("s_008" + ext)));
  for (const std::string& source : { (dir / ("s_%03d" + ext)).string(), dir.string() })
  {
    const ImageStackReader reader(source);
    EXPECT_EQ(reader.dims(), d);
    EXPECT_EQ(reader.scalarType(), svx::scalarTypeOf<T>());
    std::vector<T> back(values.size());
    reader.readBox(glm::ivec3(0), d, back.data());
    EXPECT_EQ(back, values) << source;
  }
  const ImageStackReader reader(dir.string());
  const glm::ivec3 lo(3, 5, 2), hi(20, 6, 8);
  std::vector<T> part(svx::voxelCount(hi - lo));
  reader.readBox(lo, hi, part.data());
  EXPECT_EQ(svx::test::boxMismatches(values, d, lo, hi, part), 0u);
}

/// A grey (or `channels`-channel) image of width x height, value v everywhere.
void writeImage(const fs::path& file, int width, int height, int channels = 1, unsigned char v = 7)
{
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  std::vector<unsigned char> pixels(size_t(width) * height * channels, v);
  ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
}

std::string errorOf(const std::string& source)
{
  try
  {
    ImageStackReader reader(source);
  }
  catch (const ImageStackError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ImageStack, TiffAndPngRoundTripsAreExact)
{
  expectRoundTrip<uint8_t>(".png");
  expectRoundTrip<uint16_t>(".png");
  expectRoundTrip<uint8_t>(".tif");
  expectRoundTrip<uint16_t>(".tif");
  expectRoundTrip<int16_t>(".tif");
  expectRoundTrip<int32_t>(".tiff");
  expectRoundTrip<float>(".tif");
}

TEST(ImageStack, TheBottomRowIsYZero)
{
  // Written by OpenImageIO itself, top row first: 1 in the top row, 0 below.
  const fs::path dir = scratch("rows");
  auto out = OIIO::ImageOutput::create((dir / "a.png").string());
  std::vector<unsigned char> pixels(4 * 3, 0);
  std::fill(pixels.begin(), pixels.begin() + 4, 1);
  ASSERT_TRUE(out->open((dir / "a.png").string(), OIIO::ImageSpec(4, 3, 1, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
  std::vector<unsigned char> v(12);
  ImageStackReader(dir.string()).readBox(glm::ivec3(0), glm::ivec3(4, 3, 1), v.data());
  EXPECT_EQ(v, std::vector<unsigned char>({ 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1 }));
}

TEST(ImageStack, SlicesSortByTheirNumbers)
{
  const fs::path dir = scratch("natural");
  for (int z : { 10, 2, 1, 11 })
  {
    writeImage(dir / ("slice_" + std::to_string(z) + ".png"), 3, 2, 1, static_cast<unsigned char>(z));
  }
  std::ofstream(dir / "notes.txt") << "not a slice\n";
  const ImageStackReader reader(dir.string());
  ASSERT_EQ(reader.dims(), svx::Dims(3, 2, 4));
  std::vector<unsigned char> v(24);
  reader.readBox(glm::ivec3(0), reader.dims(), v.data());
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[6], 2);
  EXPECT_EQ(v[12], 10);
  EXPECT_EQ(v[18], 11);
  // As a pattern, 10 and 11 do not follow 2.
  const std::string gap = errorOf((dir / "slice_%d.png").string());
  EXPECT_NE(gap.find("slice 3 of"), std::string::npos) << gap;
  EXPECT_NE(gap.find("is missing"), std::string::npos) << gap;
}

TEST(ImageStack, BadStacksAreClearErrors)
{
  EXPECT_NE(errorOf((scratch("empty") / "s_%04d.tif").string()).find("no file matches"), std::string::npos);
  EXPECT_NE(errorOf(scratch("nothing").string()).find("holds no .tif"), std::string::npos);

  const fs::path sizes = scratch("sizes");
  writeImage(sizes / "a0.png", 4, 4);
  writeImage(sizes / "a1.png", 4, 5);
  const std::string size = errorOf(sizes.string());
  EXPECT_NE(size.find("slice 1"), std::string::npos) << size;
  EXPECT_NE(size.find("4 x 5"), std::string::npos) << size;

  const fs::path colour = scratch("colour");
  writeImage(colour / "c.png", 4, 4, 3);
  EXPECT_NE(errorOf(colour.string()).find("3 channels"), std::string::npos);

  const fs::path mixed = scratch("mixed");
  writeImage(mixed / "m0.png", 4, 4);
  writeImage(mixed / "m1.tif", 4, 4);
  EXPECT_NE(errorOf(mixed.string()).find("mixes .png and .tif"), std::string::npos);

  const fs::path broken = scratch("broken");
  writeImage(broken / "b0.png", 4, 4);
  std::ofstream(broken / "b1.png") << "not an image";
  EXPECT_NE(errorOf(broken.string()).find("cannot read"), std::string::npos);

  EXPECT_THROW(svx::imageio::writeImageStack(
                 (scratch("float_png") / "f_%d.png").string(), svx::Dims(2), ScalarType::Float32, nullptr),
    ImageStackError);
}
