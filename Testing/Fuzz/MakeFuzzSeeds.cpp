// svxMakeFuzzSeeds OUT_DIR: the seed inputs of the fuzz targets, made with the core's own API:
//   OUT_DIR/svxFuzzStoreReader/  small real stores (labels and intensities, 1 and 2 value bytes);
//   OUT_DIR/svxFuzzBrickDecoder/ real bricks of those volumes, with the prefix of BrickFuzzInput.h;
//   OUT_DIR/svxFuzzVolumeHeader/ MetaImage, NRRD and legacy VTK headers (first byte: 0, 1, 2);
//   OUT_DIR/svxFuzzTransferFunction/ transfer functions of both forms.
#include "BrickFuzzInput.h"

#include "svx/encoding/BrickCoding.h"
#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/store/Store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
struct Seed
{
  std::string name;
  svx::SplitVoxelVolume volume;
};

/// An intensity volume whose codes need two bytes: a ramp over 0..3999 with a bright ball.
std::vector<uint16_t> makeWideIntensities(const svx::Dims& dims)
{
  std::vector<uint16_t> values(svx::voxelCount(dims));
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        const bool ball = glm::length(glm::vec3(x, y, z) - glm::vec3(dims) * 0.5f) < dims.x * 0.3f;
        values[svx::linearIndex(dims, x, y, z)] = static_cast<uint16_t>(ball ? 3999 : 100 * (x + y + z));
      }
  return values;
}

std::vector<Seed> makeVolumes()
{
  svx::OctreeOptions small;
  small.brickSize = 4;
  small.baselines = true;
  svx::OctreeOptions splitOnly;
  splitOnly.brickSize = 8;

  std::vector<Seed> seeds;
  const svx::Dims scene(12, 10, 8);
  seeds.push_back(
    { "labels", svx::buildOctree(svx::makeShapesScene(scene).data(), scene, svx::VolumeKind::Labels, small) });
  // Odd sizes: bricks clipped at every end.
  const svx::Dims odd(9, 7, 5);
  seeds.push_back({ "labels-split-only",
    svx::buildOctree(svx::makeShapesScene(odd).data(), odd, svx::VolumeKind::Labels, splitOnly) });
  const svx::Dims head(16);
  seeds.push_back(
    { "shepp-logan", svx::buildOctree(svx::makeSheppLogan(head).data(), head, svx::VolumeKind::Intensity, small) });
  const svx::Dims wide(10, 8, 6);
  seeds.push_back(
    { "wide-intensity", svx::buildOctree(makeWideIntensities(wide).data(), wide, svx::VolumeKind::Intensity, small) });
  return seeds;
}

void writeFile(const fs::path& path, const std::vector<uint8_t>& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out)
  {
    throw std::runtime_error(path.string() + ": cannot write");
  }
}

void writeTexts(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& texts)
{
  fs::create_directories(dir);
  for (const auto& [name, text] : texts)
  {
    writeFile(dir / name, std::vector<uint8_t>(text.begin(), text.end()));
  }
}

/// The first cells of a volume's finest split level and of its nearest pyramid's level 0, as bricks.
void writeBricks(const fs::path& dir, const Seed& seed)
{
  const int valueBytes = seed.volume.info.codec.valueBytes();
  const std::vector<svx::SplitVoxel>& voxels = seed.volume.levels.front().voxels;
  const std::vector<svx::SplitVoxel> split(voxels.begin(), voxels.begin() + std::min<size_t>(voxels.size(), 64));
  writeFile(dir / (seed.name + "-split"),
    svx::fuzz::makeBrickInput(split.size(), valueBytes, svx::encodeBrick(split, valueBytes)));
  if (!seed.volume.nearest.empty())
  {
    const std::vector<uint16_t>& codes = seed.volume.nearest.front().codes;
    const std::vector<uint16_t> values(codes.begin(), codes.begin() + std::min<size_t>(codes.size(), 64));
    writeFile(dir / (seed.name + "-values"),
      svx::fuzz::makeBrickInput(values.size(), valueBytes, svx::encodeValueBrick(values, valueBytes)));
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path stores = out / "svxFuzzStoreReader";
  const fs::path bricks = out / "svxFuzzBrickDecoder";
  fs::create_directories(stores);
  fs::create_directories(bricks);
  for (const Seed& seed : makeVolumes())
  {
    svx::writeStore((stores / (seed.name + ".svx")).string(), seed.volume);
    writeBricks(bricks, seed);
  }
  writeFile(bricks / "empty-brick", svx::fuzz::makeBrickInput(0, 1, svx::encodeBrick({}, 1)));
  writeTexts(out / "svxFuzzVolumeHeader",
    { { "metaimage-raw", std::string(1, '\0') + "ObjectType = Image\nNDims = 3\nDimSize = 64 32 16\n"
                                                 "ElementSpacing = 0.5 0.5 1\nOffset = 1 2 3\n"
                                                 "ElementType = MET_SHORT\nElementByteOrderMSB = False\n"
                                                 "HeaderSize = -1\nElementDataFile = volume.raw\n" },
      { "metaimage-local", std::string(1, '\0') + "NDims = 3\nDimSize = 2 2 2\nElementNumberOfChannels = 1\n"
                                                   "ElementType = MET_UCHAR\nCompressedData = False\n"
                                                   "ElementDataFile = LOCAL\n" + std::string(8, '\7') },
      { "nrrd-attached", std::string(1, '\1') + "NRRD0004\n# comment\ntype: unsigned short\ndimension: 3\n"
                                                 "sizes: 4 3 2\nspacings: 1 1 2\nencoding: raw\n"
                                                 "endian: big\nspace origin: (0,0,0)\nkey:=value\n\n" +
          std::string(48, '\1') },
      { "nrrd-detached", std::string(1, '\1') + "NRRD0005\ntype: float\ndimension: 4\nsizes: 3 8 8 8\n"
                                                 "encoding: gzip\ndata file: volume.raw.gz\nbyte skip: -1\n" },
      { "legacy-binary", std::string(1, '\2') + "# vtk DataFile Version 3.0\nseed\nBINARY\n"
                                                 "DATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 2\nSPACING 1 1 1\n"
                                                 "ORIGIN 0 0 0\nPOINT_DATA 12\nSCALARS s short 1\n"
                                                 "LOOKUP_TABLE default\n" + std::string(24, '\3') } });
  writeTexts(out / "svxFuzzTransferFunction",
    { { "intensity", R"({"unit_distance": 0.5, "shade": true, "color": [[0, 0, 0, 0], [255, 1, 0.5, 0.25]],
                        "opacity": [[0, 0], [100, 0.2], [255, 1]]})" },
      { "labels", R"({"shade": false, "labels": {"1": [1, 0, 0, 0.9], "2.5": [0, 1, 0, 1], "-3": [0, 0, 1, 0.5]}})" } });
  return 0;
}
