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

// THMC_INLINE marks the small functions of the per-step path (frame, history rotation, the parts'
// steps): inlined into the step whatever the translation unit around them, so the scalar law and
// each batch width get the same code whether or not other instantiations share the unit.
#if defined(__CUDACC__) || defined(__HIPCC__)
#define THMC_INLINE __forceinline__
#elif defined(__GNUC__) || defined(__clang__)
#define THMC_INLINE inline __attribute__((always_inline))
#else
#define THMC_INLINE inline
#endif
// THMC_NOINLINE keeps a path that most steps skip (a bond breaking, a large spin angle) out of
// the inlined step.
#if defined(__CUDACC__) || defined(__HIPCC__)
#define THMC_NOINLINE __noinline__
#elif defined(__GNUC__) || defined(__clang__)
#define THMC_NOINLINE __attribute__((noinline))
#else
#define THMC_NOINLINE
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
