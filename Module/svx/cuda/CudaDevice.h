/**
 * @file CudaDevice.h
 * @brief Whether a CUDA device can run the project's kernels (plain C++ header).
 */
#pragma once

#include <string>

namespace svx::cuda
{

/// True when a CUDA device is usable; otherwise false with the reason in *why.
bool deviceAvailable(std::string* why = nullptr);

/// Name of device 0, or an empty string.
std::string deviceName();

} // namespace svx::cuda
