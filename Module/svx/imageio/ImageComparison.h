/**
 * @file ImageComparison.h
 * @brief Two images compared through OpenImageIO (ImageBufAlgo::compare): the figures the
 * baseline-image tests check and `svx compare` prints.
 */
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace svx::imageio
{

/// Images that cannot be compared (unreadable, of different sizes); the message says why.
class ImageComparisonError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Values are on OpenImageIO's scale: 0 to 1 for 8 and 16-bit images (255 and 65535 are 1).
struct ImageDifference
{
  int width = 0;
  int height = 0;
  int channels = 0;           ///< how many were compared
  double psnr = 0.0;          ///< dB, over the compared channels; infinite for equal images
  double rmsDifference = 0.0; ///< root mean square, over every compared value
  double largestDifference = 0.0;
  size_t pixelsOver = 0;     ///< pixels with a channel that differs by more than the threshold
  double fractionOver = 0.0; ///< pixelsOver / pixels
};

/// Compares the first `channels` channels of two images of the same size (all of them when
/// they have fewer). Throws ImageComparisonError.
ImageDifference compareImages(const std::string& a, const std::string& b, double threshold, int channels = 3);

} // namespace svx::imageio
