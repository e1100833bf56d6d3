/**
 * @file Phantoms.h
 * @brief The embedded default volumes the project generates itself: a labelled scene of
 * analytic shapes and the 3-D Shepp-Logan head phantom (a CT-like intensity volume).
 */
#pragma once

#include "../Volume.h"

#include <cstdint>
#include <vector>

namespace svx
{

/// Labels 0 (background) to 6: sphere, tilted box, cylinder, torus, thin tilted plate, cone.
std::vector<uint8_t> makeShapesScene(const Dims& dims);

/// The modified 3-D Shepp-Logan phantom (ten ellipsoids) scaled to 0..255, with the partial
/// volume of a scan (voxels that a surface crosses hold their mean density) and Gaussian noise of the given standard deviation (fixed seed, so the volume is reproducible).
std::vector<uint8_t> makeSheppLogan(const Dims& dims, double noiseSigma = 3.0);

} // namespace svx
