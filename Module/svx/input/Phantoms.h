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
/// volume of a scan (voxels that a surface crosses hold their mean density) and Gaussian noise
/// of the given standard deviation (a fixed function of each voxel's index, so the volume is
/// reproducible).
std::vector<uint8_t> makeSheppLogan(const Dims& dims, double noiseSigma = 3.0);

/// Slices [z0, z1) of those volumes, x fastest, into `out` (dims.x dims.y (z1 - z0) values):
/// the same voxels as the whole volume's, for volumes too large to hold at once.
void makeShapesSlab(const Dims& dims, int z0, int z1, uint8_t* out);
void makeSheppLoganSlab(const Dims& dims, int z0, int z1, double noiseSigma, uint8_t* out);

} // namespace svx
