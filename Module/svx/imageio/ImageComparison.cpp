#include "ImageComparison.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace svx::imageio
{

namespace
{
OIIO::ImageBuf load(const std::string& path)
{
  // Colours as stored: PNG's alpha is not multiplied in (it is not compared by default).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf image(path, 0, 0, nullptr, &config);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT))
  {
    std::string why = image.geterror();
    while (!why.empty() && why.back() == '\n')
    {
      why.pop_back();
    }
    throw ImageComparisonError("cannot read " + path + ": " + (why.empty() ? "not a readable image" : why));
  }
  return image;
}
} // namespace

ImageDifference compareImages(const std::string& a, const std::string& b, double threshold, int channels)
{
  const OIIO::ImageBuf first = load(a), second = load(b);
  const OIIO::ImageSpec &sa = first.spec(), &sb = second.spec();
  if (sa.width != sb.width || sa.height != sb.height || sa.depth != sb.depth)
  {
    throw ImageComparisonError(a + " is " + std::to_string(sa.width) + " x " + std::to_string(sa.height) + ", " + b +
      " is " + std::to_string(sb.width) + " x " + std::to_string(sb.height));
  }
  OIIO::ROI roi = first.roi();
  roi.chend = std::min({ channels, sa.nchannels, sb.nchannels });
  const float t = static_cast<float>(threshold);
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(first, second, t, t, roi);
  // (r.error only says that some value failed the threshold.)
  if (first.has_error() || second.has_error())
  {
    throw ImageComparisonError("cannot compare " + a + " with " + b + ": " + first.geterror() + second.geterror());
  }
  ImageDifference d;
  d.width = sa.width;
  d.height = sa.height;
  d.channels = roi.chend;
  d.rmsDifference = r.rms_error;
  d.psnr = r.rms_error > 0.0 ? 20.0 * std::log10(1.0 / r.rms_error) : std::numeric_limits<double>::infinity();
  d.largestDifference = r.maxerror;
  d.pixelsOver = static_cast<size_t>(r.nfail);
  d.fractionOver = double(r.nfail) / (double(sa.width) * sa.height * std::max(sa.depth, 1));
  return d;
}

} // namespace svx::imageio
