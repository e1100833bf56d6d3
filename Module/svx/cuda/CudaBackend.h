/**
 * @file CudaBackend.h
 * @brief The CUDA ray caster (plain C++ header): the device brick pool and the frame's tables
 * in device memory, copies through a page-locked staging buffer on one stream, and a kernel
 * that runs the per-ray code of RayCaster.h, one thread per pixel.
 */
#pragma once

#include "../render/DeviceBackend.h"

#include <memory>

namespace svx::cuda
{

/// The backend on CUDA device 0. Throws std::runtime_error naming the reason when there is no
/// usable device.
std::unique_ptr<DeviceBackend> makeCudaBackend();

/// Device 0's peak memory bandwidth, bytes per second (memory clock x bus width x 2); 0 when
/// there is no device.
double peakBandwidth();

} // namespace svx::cuda
