// Value codes: label palettes and intensity mappings, with their byte widths.
#include "svx/encoding/ValueCodec.h"
#include "svx/encoding/VolumeEncoding.h"

#include <gtest/gtest.h>

TEST(ValueCodec, LabelPaletteIsSortedAndExact)
{
  const std::vector<int16_t> labels = { 12175, 0, 2, 41, 2, 0, -5 };
  const svx::ValueCodec codec = svx::makeCodec(svx::VolumeKind::Labels, labels.data(), labels.size());
  EXPECT_EQ(codec.codeCount(), 5);
  EXPECT_EQ(codec.valueBytes(), 1);
  std::vector<uint16_t> codes(labels.size());
  svx::encodeValues(labels.data(), labels.size(), codec, codes.data());
  EXPECT_EQ(codes, (std::vector<uint16_t>{ 4, 1, 2, 3, 2, 1, 0 }));
  std::vector<int16_t> back(labels.size());
  svx::decodeCodes(codes.data(), codes.size(), codec, back.data());
  EXPECT_EQ(back, labels);
}

TEST(ValueCodec, MoreThan256LabelsTakeTwoBytes)
{
  std::vector<int32_t> labels(300);
  for (int i = 0; i < 300; ++i)
  {
    labels[i] = 1000 * i;
  }
  const svx::ValueCodec codec = svx::makeCodec(svx::VolumeKind::Labels, labels.data(), labels.size());
  EXPECT_EQ(codec.valueBytes(), 2);
  EXPECT_EQ(codec.encode(299000.0), 299);
  EXPECT_THROW(codec.encode(1.0), std::invalid_argument);
}

TEST(ValueCodec, TooManyLabelsIsAnError)
{
  std::vector<int32_t> labels(70000);
  for (int i = 0; i < 70000; ++i)
  {
    labels[i] = i;
  }
  EXPECT_THROW(svx::makeCodec(svx::VolumeKind::Labels, labels.data(), labels.size()), std::invalid_argument);
}

TEST(ValueCodec, IntensityWidthsFollowTheScalarType)
{
  const std::vector<int8_t> i8 = { -128, 0, 127 };
  const svx::ValueCodec c8 = svx::makeCodec(svx::VolumeKind::Intensity, i8.data(), i8.size());
  EXPECT_EQ(c8.valueBytes(), 1);
  EXPECT_EQ(c8.encode(-128), 0);
  EXPECT_EQ(c8.decode(255), 127);

  const std::vector<int16_t> i16 = { -1000, 3926 };
  const svx::ValueCodec c16 = svx::makeCodec(svx::VolumeKind::Intensity, i16.data(), i16.size());
  EXPECT_EQ(c16.valueBytes(), 2);
  EXPECT_TRUE(c16.isExact());
  EXPECT_EQ(c16.decode(c16.encode(-1000)), -1000);

  // int32 CT in Hounsfield units: a range of 4590 values fits 16 bits exactly.
  const std::vector<int32_t> hu = { -1207, 0, 3382 };
  const svx::ValueCodec c32 = svx::makeCodec(svx::VolumeKind::Intensity, hu.data(), hu.size());
  EXPECT_TRUE(c32.isExact());
  EXPECT_EQ(c32.decode(c32.encode(3382)), 3382);
  EXPECT_DOUBLE_EQ(c32.toCodeUnits(10.0), 10.0);

  const std::vector<float> f = { -1.0f, 0.25f, 3.0f };
  const svx::ValueCodec cf = svx::makeCodec(svx::VolumeKind::Intensity, f.data(), f.size());
  EXPECT_FALSE(cf.isExact());
  EXPECT_NEAR(cf.decode(cf.encode(0.25)), 0.25, 4.0 / 65535.0);
  EXPECT_NEAR(cf.toCodeUnits(4.0), 65535.0, 1e-6);
}

TEST(ValueCodec, NonFiniteValuesAreRejected)
{
  const std::vector<float> f = { 1.0f, std::numeric_limits<float>::quiet_NaN() };
  EXPECT_THROW(svx::makeCodec(svx::VolumeKind::Intensity, f.data(), f.size()), std::invalid_argument);
}
