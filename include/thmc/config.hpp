// thmc: configuration shared by every header (version, host/device annotation, assertions).
#pragma once

#define THMC_VERSION_MAJOR 0
#define THMC_VERSION_MINOR 1
#define THMC_VERSION_PATCH 0

// THMC_HD marks every kernel function callable from host and device code.
// Under nvcc it expands to __host__ __device__; elsewhere to nothing.
#if defined(__CUDACC__) || defined(__HIPCC__)
#define THMC_HD __host__ __device__
#else
#define THMC_HD
#endif

// THMC_ASSERT checks preconditions of noexcept kernels in debug builds only.
// Public (checked) entry points validate their arguments and throw thmc::invalid_argument instead.
#ifndef THMC_ASSERT
#if defined(NDEBUG) || defined(__CUDA_ARCH__)
#define THMC_ASSERT(cond) ((void)0)
#else
#include <cassert>
#define THMC_ASSERT(cond) assert(cond)
#endif
#endif
