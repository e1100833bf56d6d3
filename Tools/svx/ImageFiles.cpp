#include "ImageFiles.h"

#include "Commands.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

namespace svxtool
{

namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Writes rows top first (the renderer's rows are bottom first).
template<class T>
void write(
  const std::string& path, int width, int height, int channels, OIIO::TypeDesc type, const std::vector<T>& data)
{
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    throw CommandError{ "cannot write " + path + ": " + OIIO::geterror() };
  }
  const OIIO::ImageSpec spec(width, height, channels, type);
  const OIIO::stride_t row = static_cast<OIIO::stride_t>(sizeof(T)) * channels * width;
  const T* last = data.data() + static_cast<size_t>(height - 1) * width * channels;
  if (!out->open(path, spec) || !out->write_image(type, last, OIIO::AutoStride, -row) || !out->close())
  {
    throw CommandError{ "cannot write " + path + ": " + out->geterror() };
  }
}
} // namespace

void writeImage(const std::string& path, const svx::RenderedImage& image)
{
  if (endsWith(path, ".exr") || endsWith(path, ".EXR"))
  {
    std::vector<float> rgba;
    rgba.reserve(image.rgba.size() * 4);
    for (const glm::vec4& p : image.rgba)
    {
      rgba.insert(rgba.end(), { p.r, p.g, p.b, p.a });
    }
    write(path, image.width, image.height, 4, OIIO::TypeDesc::FLOAT, rgba);
    return;
  }
  std::vector<uint8_t> rgb;
  rgb.reserve(image.rgba.size() * 3);
  for (const glm::vec4& p : image.rgba)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb.push_back(static_cast<uint8_t>(std::clamp(std::round(p[c] * 255.0f), 0.0f, 255.0f)));
    }
  }
  write(path, image.width, image.height, 3, OIIO::TypeDesc::UINT8, rgb);
}

void writeIdMap(const std::string& path, const svx::RenderedImage& image, const svx::ValueCodec& codec)
{
  std::vector<uint16_t> ids(image.hitCode.size(), 0);
  for (size_t i = 0; i < ids.size(); ++i)
  {
    if (image.hitDepth[i] >= 0.0f)
    {
      ids[i] = static_cast<uint16_t>(std::clamp(std::round(codec.decode(image.hitCode[i]) + 1.0), 1.0, 65535.0));
    }
  }
  write(path, image.width, image.height, 1, OIIO::TypeDesc::UINT16, ids);
}

} // namespace svxtool
