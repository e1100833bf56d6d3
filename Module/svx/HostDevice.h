/**
 * @file HostDevice.h
 * @brief SVX_HOSTDEV marks functions that both the CPU and the CUDA code paths call.
 */
#pragma once

#if defined(__CUDACC__)
#define SVX_HOSTDEV __host__ __device__
#else
#define SVX_HOSTDEV
#endif
