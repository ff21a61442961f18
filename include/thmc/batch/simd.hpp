// thmc: the one header through which the batched contact law (thmc/batch.hpp) reaches a vector
// library. Nothing else in thmc names a vector type or an intrinsic.
//
// The library is std::experimental::simd (the Parallelism TS 2, shipped with libstdc++ since
// g++ 11): it is part of the compiler's own standard library, so the batch adds no dependency to
// thmc (header-only, built by every consumer with the toolchain it already has); its native ABI
// is the widest vector the target compiles for (8 doubles / 16 floats with AVX-512, 4 / 8 with
// AVX2, 2 / 4 with SSE2), its fixed_size ABI gives any width in portable code, and its scalar ABI
// is the width-1 fallback. The operations used are IEEE add, subtract, multiply, divide, sqrt,
// compare and select, which are correctly rounded in every ABI, so a lane computes what the
// scalar law computes. (Google Highway and xsimd, the Debian-packaged alternatives, would add a
// package to every consumer's build for the same operations.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <experimental/simd>

namespace thmc {
namespace batch {
namespace simd {

namespace stdx = std::experimental;

/// The widest vector of Real the target compiles for.
template <class Real>
using native_abi = stdx::simd_abi::native<Real>;
/// Exactly N lanes, whatever the target (several registers, or scalar code, underneath).
template <class Real, std::size_t N>
using fixed_abi = stdx::simd_abi::deduce_t<Real, static_cast<int>(N)>;
/// One lane: the portable fallback.
using scalar_abi = stdx::simd_abi::scalar;

template <class Real, class Abi>
using pack = stdx::simd<Real, Abi>;
template <class Real, class Abi>
using mask = stdx::simd_mask<Real, Abi>;

template <class Real, class Abi>
inline constexpr std::size_t width = stdx::simd_size_v<Real, Abi>;
/// Alignment of a lane array (bytes) for aligned loads and stores.
template <class Real, class Abi>
inline constexpr std::size_t alignment = stdx::memory_alignment_v<pack<Real, Abi>>;

template <class Real, class Abi>
inline pack<Real, Abi> load(const Real* p) noexcept {
  return pack<Real, Abi>(p, stdx::vector_aligned);
}
template <class Real, class Abi>
inline void store(const pack<Real, Abi>& v, Real* p) noexcept {
  v.copy_to(p, stdx::vector_aligned);
}
/// m ? a : b, lane by lane.
template <class Real, class Abi>
inline pack<Real, Abi> select(const mask<Real, Abi>& m, const pack<Real, Abi>& a, const pack<Real, Abi>& b) noexcept {
  pack<Real, Abi> r = b;
  stdx::where(m, r) = a;
  return r;
}
// g++ 12's AVX-512 sqrt intrinsic reads a deliberately undefined register and warns about it
// (-Wuninitialized, GCC PR 105593) wherever it is inlined: silenced here, for this call only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <class Real, class Abi>
inline pack<Real, Abi> sqrt(const pack<Real, Abi>& v) noexcept {
  return stdx::sqrt(v);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
template <class Real, class Abi>
inline pack<Real, Abi> fabs(const pack<Real, Abi>& v) noexcept {
  return stdx::fabs(v);
}
template <class Real, class Abi>
inline pack<Real, Abi> copysign(const pack<Real, Abi>& magnitude, const pack<Real, Abi>& sign) noexcept {
  return stdx::copysign(magnitude, sign);
}
template <class Real, class Abi>
inline bool any(const mask<Real, Abi>& m) noexcept {
  return stdx::any_of(m);
}
template <class Real, class Abi>
inline bool all(const mask<Real, Abi>& m) noexcept {
  return stdx::all_of(m);
}
/// Lane bits of m (lane l -> bit l); width <= 64.
template <class Real, class Abi>
inline std::uint64_t bits(const mask<Real, Abi>& m) noexcept {
  std::uint64_t b = 0;
  for (std::size_t l = 0; l < width<Real, Abi>; ++l)
    if (m[l]) b |= std::uint64_t{1} << l;
  return b;
}

}  // namespace simd
}  // namespace batch
}  // namespace thmc
