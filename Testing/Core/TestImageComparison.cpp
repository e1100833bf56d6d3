// Images compared through OpenImageIO against sums done by hand: the PSNR of known
// differences, the largest one, pixels over a threshold counted once whatever their channels,
// channels past the compared ones ignored; other sizes and unreadable files are errors.
#include "svx/imageio/ImageComparison.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using svx::imageio::compareImages;
using svx::imageio::ImageComparisonError;

constexpr int W = 10, H = 8;

std::string writeRgba(const std::string& name, const std::vector<unsigned char>& pixels, int width = W)
{
  const fs::path dir = fs::temp_directory_path() / ("svx_compare_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(width, int(pixels.size() / 4 / width), 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1); // the colours as given, whatever the alpha
  EXPECT_TRUE(out && out->open(path, spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
  return path;
}

std::vector<unsigned char> gradient()
{
  std::vector<unsigned char> p(W * H * 4);
  for (size_t i = 0; i < p.size(); ++i)
  {
    p[i] = static_cast<unsigned char>((i * 37) % 200 + 20);
  }
  return p;
}
} // namespace

TEST(ImageComparison, KnownDifferencesGiveTheirFigures)
{
  std::vector<unsigned char> a = gradient(), b = a;
  const auto at = [](int x, int y, int c) { return (size_t(y) * W + x) * 4 + c; };
  b[at(2, 3, 0)] += 51; // one pixel over the threshold in two channels
  b[at(2, 3, 1)] -= 20;
  b[at(5, 5, 2)] += 5; // one under it
  for (int i = 0; i < W * H; ++i)
  {
    b[size_t(i) * 4 + 3] = 0; // alpha, not compared
  }
  const auto d = compareImages(writeRgba("a.png", a), writeRgba("b.png", b), 8.0 / 255.0);
  EXPECT_EQ(d.width, W);
  EXPECT_EQ(d.height, H);
  EXPECT_EQ(d.channels, 3);
  EXPECT_EQ(d.pixelsOver, 1u);
  EXPECT_DOUBLE_EQ(d.fractionOver, 1.0 / (W * H));
  EXPECT_NEAR(d.largestDifference, 51.0 / 255.0, 1e-6);
  const double rms = std::sqrt((51.0 * 51.0 + 20.0 * 20.0 + 5.0 * 5.0) / (W * H * 3)) / 255.0;
  EXPECT_NEAR(d.rmsDifference, rms, 1e-6);
  EXPECT_NEAR(d.psnr, 20.0 * std::log10(1.0 / rms), 1e-4);

  const auto same = compareImages(writeRgba("a2.png", a), writeRgba("a3.png", a), 0.0);
  EXPECT_TRUE(std::isinf(same.psnr));
  EXPECT_EQ(same.pixelsOver, 0u);
  // With alpha compared, every pixel differs.
  EXPECT_EQ(compareImages(writeRgba("a4.png", a), writeRgba("b4.png", b), 8.0 / 255.0, 4).pixelsOver, size_t(W * H));
}

TEST(ImageComparison, OtherSizesAndUnreadableFilesAreErrors)
{
  const std::vector<unsigned char> a = gradient();
  const std::string small = writeRgba("small.png", std::vector<unsigned char>(a.begin(), a.begin() + 4 * 5 * 8), 5);
  try
  {
    compareImages(writeRgba("big.png", a), small, 0.0);
    FAIL() << "no error";
  }
  catch (const ImageComparisonError& e)
  {
    EXPECT_NE(std::string(e.what()).find("is 10 x 8"), std::string::npos) << e.what();
  }
  const std::string junk = (fs::temp_directory_path() / "svx_compare_junk.png").string();
  std::ofstream(junk) << "not an image";
  EXPECT_THROW(compareImages(junk, small, 0.0), ImageComparisonError);
  EXPECT_THROW(compareImages(small, junk + ".missing", 0.0), ImageComparisonError);
}
