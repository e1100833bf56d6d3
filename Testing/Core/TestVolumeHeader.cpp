// MetaImage and NRRD headers: what a good one says, and a clear VolumeHeaderError naming the
// file for each way a header can lie or be malformed.
#include "svx/input/VolumeHeader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
void expectError(const std::string& text, bool nrrd, const std::string& fragment)
{
  try
  {
    nrrd ? svx::parseNrrdHeader(text, "dir/bad.nrrd") : svx::parseMetaImageHeader(text, "dir/bad.mhd");
    FAIL() << "accepted: " << text;
  }
  catch (const svx::VolumeHeaderError& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find(nrrd ? "dir/bad.nrrd" : "dir/bad.mhd"), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

std::string metaImage(const std::string& dims, const std::string& type = "MET_SHORT", const std::string& extra = "")
{
  return "ObjectType = Image\nNDims = 3\nDimSize = " + dims + "\nElementType = " + type + "\n" + extra +
    "ElementDataFile = v.raw\n";
}
} // namespace

TEST(VolumeHeader, MetaImageFields)
{
  const svx::VolumeHeader h = svx::parseMetaImageHeader(
    metaImage("64 32 16", "MET_USHORT", "ElementSpacing = 0.5 0.25 2\nOffset = 1 -2 3\nElementByteOrderMSB = True\n"),
    "data/scan.mhd");
  EXPECT_EQ(h.dims, (std::array<int64_t, 3>{ 64, 32, 16 }));
  EXPECT_EQ(h.type, svx::ScalarType::UInt16);
  EXPECT_EQ(h.dataFile, (fs::path("data") / "v.raw").string());
  EXPECT_EQ(h.dataOffset, 0);
  EXPECT_TRUE(h.bigEndian && h.raw && h.streamable);
  EXPECT_EQ(h.spacing, (std::array<double, 3>{ 0.5, 0.25, 2 }));
  EXPECT_EQ(h.origin, (std::array<double, 3>{ 1, -2, 3 }));
  EXPECT_EQ(h.dataBytes(), 64u * 32 * 16 * 2);
}

TEST(VolumeHeader, LocalDataStartsAfterTheHeader)
{
  const std::string header = "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  const svx::VolumeHeader h = svx::parseMetaImageHeader(header + "12345678", "x.mha");
  EXPECT_EQ(h.dataFile, "x.mha");
  EXPECT_EQ(h.dataOffset, static_cast<int64_t>(header.size()));
}

TEST(VolumeHeader, MetaImageLies)
{
  expectError(metaImage("-8 8 8"), false, "at least 1");
  expectError(metaImage("8 0 8"), false, "at least 1");
  expectError(metaImage("4294967296 8 8"), false, "exceeds the largest dimension");
  expectError(metaImage("2097152 2097152 2097152", "MET_DOUBLE"), false, "2^63");
  expectError(metaImage("99999999999999999999 8 8"), false, "not an integer");
  expectError(metaImage("8 8"), false, "does not give NDims = 3");
  expectError(metaImage("8 8.5 8"), false, "not an integer");
  expectError(metaImage("8 8 8", "MET_LONG_LONG"), false, "not supported");
  expectError(metaImage("8 8 8", "MET_SHORT", "ElementNumberOfChannels = 0\n"), false, "between 1 and 256");
  expectError(metaImage("8 8 8", "MET_SHORT", "HeaderSize = -7\n"), false, "-1 or more");
  expectError("NDims = 3\nDimSize = 8 8 8\n", false, "no ElementDataFile");
  expectError("\x01\x02\x03binary", false, "not a MetaImage header");
  expectError("NDims = 5\nElementDataFile = v.raw\n", false, "NDims '5'");
}

TEST(VolumeHeader, NrrdFields)
{
  const std::string header = "NRRD0004\n# a comment\ntype: short\ndimension: 4\nsizes: 2 5 6 7\n"
                             "encoding: raw\nendian: big\nspacings: NaN 1 1.5 2\nspace origin: (1,2,3)\n"
                             "key:=a: value\n\n";
  const svx::VolumeHeader h = svx::parseNrrdHeader(header + std::string(840, '\0'), "a/b.nrrd");
  EXPECT_EQ(h.dims, (std::array<int64_t, 3>{ 5, 6, 7 }));
  EXPECT_EQ(h.components, 2);
  EXPECT_EQ(h.type, svx::ScalarType::Int16);
  EXPECT_EQ(h.dataFile, "a/b.nrrd");
  EXPECT_EQ(h.dataOffset, static_cast<int64_t>(header.size()));
  EXPECT_TRUE(h.bigEndian && h.raw);
  EXPECT_EQ(h.origin, (std::array<double, 3>{ 1, 2, 3 }));
  EXPECT_EQ(h.dataBytes(), 5u * 6 * 7 * 2 * 2);

  const svx::VolumeHeader detached = svx::parseNrrdHeader(
    "NRRD0005\ntype: float\ndimension: 3\nsizes: 4 4 4\nencoding: gzip\ndata file: ../raw/v.raw.gz\n", "a/b.nhdr");
  EXPECT_EQ(detached.dataFile, (fs::path("a") / "../raw/v.raw.gz").string());
  EXPECT_FALSE(detached.raw);
}

TEST(VolumeHeader, NrrdLies)
{
  const auto nrrd = [](const std::string& fields) { return "NRRD0004\n" + fields + "encoding: raw\n\n"; };
  expectError("NRRX0004\n", true, "not a NRRD file");
  expectError(nrrd("type: uchar\ndimension: 3\nsizes: 8 -8 8\n"), true, "at least 1");
  expectError(nrrd("type: int64\ndimension: 3\nsizes: 8 8 8\n"), true, "'int64' is not supported");
  expectError(nrrd("type: uchar\ndimension: 3\nsizes: 8 8\n"), true, "does not give dimension = 3");
  expectError(nrrd("type: uchar\ndimension: 6\nsizes: 1 1 1 1 1 1\n"), true, "dimension '6'");
  expectError(nrrd("type: uchar\ndimension: 4\nsizes: 999 8 8 8\n"), true, "between 1 and 256");
  expectError(nrrd("type: uchar\ndimension: 3\nsizes: 8 8 8\nbyte skip: -5\n"), true, "-1 or more");
  expectError("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\n", true, "no encoding");
  expectError("NRRD0004\ntype uchar\n", true, "malformed NRRD header line");
}

TEST(VolumeHeader, DataFilesAreCheckedAgainstTheHeader)
{
  const fs::path dir = fs::temp_directory_path() / ("svx-header-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text)
  { std::ofstream((dir / name).string(), std::ios::binary) << text; };
  write("v.raw", std::string(8 * 8 * 8 * 2 - 1, 'x')); // one byte short of 8^3 shorts
  write("short.mhd", metaImage("8 8 8"));
  write("fits.mhd", metaImage("8 8 4"));
  write("folder.mhd", "NDims = 3\nDimSize = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = .\n");
  write("lost.mhd", "NDims = 3\nDimSize = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = gone.raw\n");
  const auto expectFileError = [&](const std::string& name, const std::string& fragment)
  {
    try
    {
      svx::readVolumeHeader((dir / name).string(), svx::VolumeFormat::MetaImage);
      FAIL() << name << " was accepted";
    }
    catch (const svx::VolumeHeaderError& e)
    {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectFileError("short.mhd", "holds 1023 bytes");
  expectFileError("folder.mhd", "is not a regular file");
  expectFileError("lost.mhd", "does not exist");
  expectFileError("missing.mhd", "no such file");
  EXPECT_EQ(svx::readVolumeHeader((dir / "fits.mhd").string(), svx::VolumeFormat::MetaImage).dims[2], 4);
  fs::remove_all(dir);
}

TEST(VolumeHeader, LegacyVtk)
{
  const auto legacy = [](const std::string& mode, const std::string& dims, const std::string& points,
                        const std::string& type = "unsigned_char")
  {
    return "# vtk DataFile Version 3.0\ntitle\n" + mode + "\nDATASET STRUCTURED_POINTS\nDIMENSIONS " + dims +
      "\nSPACING 1 2 3\nORIGIN 0 0 0\nPOINT_DATA " + points + "\nSCALARS s " + type + " 1\nLOOKUP_TABLE default\n";
  };
  const std::string header = legacy("BINARY", "4 3 2", "24", "short");
  const svx::VolumeHeader h = svx::parseLegacyVtkHeader(header + std::string(48, '\0'), "v.vtk");
  EXPECT_EQ(h.dims, (std::array<int64_t, 3>{ 4, 3, 2 }));
  EXPECT_EQ(h.type, svx::ScalarType::Int16);
  EXPECT_EQ(h.dataOffset, static_cast<int64_t>(header.size()));
  EXPECT_EQ(h.spacing, (std::array<double, 3>{ 1, 2, 3 }));
  EXPECT_TRUE(h.raw && h.bigEndian);
  EXPECT_EQ(svx::parseLegacyVtkHeader(legacy("ASCII", "4 3 2", "24"), "v.vtk").minimumDataBytes(), 47u);
  const auto expectLegacyError = [](const std::string& text, const std::string& fragment)
  {
    try
    {
      svx::parseLegacyVtkHeader(text, "dir/bad.vtk");
      FAIL() << "accepted: " << text;
    }
    catch (const svx::VolumeHeaderError& e)
    {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectLegacyError(legacy("ASCII", "2000000 2000000 2000000", "8000000000000000000"), "2^63");
  expectLegacyError(legacy("ASCII", "4 3 2", "25"), "is not the number of points");
  expectLegacyError(legacy("ASCII", "4 -3 2", "24"), "at least 1");
  expectLegacyError(legacy("ASCII", "4 3 2", "24", "vtkIdType"), "not supported");
  expectLegacyError(legacy("TEXT", "4 3 2", "24"), "ASCII or BINARY");
  expectLegacyError("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n", "STRUCTURED_POINTS");
  expectLegacyError("hello", "not a legacy VTK file");
  // Found by the fuzzer: a blank third line skipped the ASCII/BINARY check.
  expectLegacyError("# vtk DataFile Version 3.0\nt\n\nDATASET STRUCTURED_POINTS\n", "ASCII or BINARY");
  // A number with a NUL inside is not a number.
  expectLegacyError(legacy("ASCII", std::string("4 3 2\0" "7", 6), "24"), "not an integer");
}
