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

#include <array>
#include <cstddef>
#include <cstdint>
#include <experimental/simd>

#include "thmc/math/lane.hpp"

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
THMC_INLINE pack<Real, Abi> select(const mask<Real, Abi>& m, const pack<Real, Abi>& a, const pack<Real, Abi>& b) noexcept {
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

namespace lane {
/// A SIMD pack as the lane type of the law's parts (thmc/math/lane.hpp): one contact per lane.
template <class Real, class Abi>
struct LaneTraits<std::experimental::simd<Real, Abi>, void> {
  using L = std::experimental::simd<Real, Abi>;
  using scalar = Real;
  using mask = std::experimental::simd_mask<Real, Abi>;
  static constexpr std::size_t width = batch::simd::width<Real, Abi>;
  template <class T>
  using code = std::array<T, width>;

  static L select(const mask& m, const L& a, const L& b) noexcept { return batch::simd::select(m, a, b); }
  static L sqrt(const L& x) noexcept { return batch::simd::sqrt(x); }
  static L fabs(const L& x) noexcept { return batch::simd::fabs(x); }
  static L copysign(const L& magnitude, const L& sign) noexcept { return batch::simd::copysign(magnitude, sign); }
  static Real get(const L& v, std::size_t l) noexcept { return v[l]; }
  static void set(L& v, std::size_t l, Real x) noexcept { v[l] = x; }
  template <class T>
  static T& code_at(std::array<T, width>& c, std::size_t l) noexcept { return c[l]; }
  template <class T>
  static const T& code_at(const std::array<T, width>& c, std::size_t l) noexcept { return c[l]; }
  template <class T>
  static mask equal(const std::array<T, width>& c, T value) noexcept {
    return L([&](auto l) { return c[l] == value ? Real(1) : Real(0); }) == L(Real(1));
  }
};
template <class Real, class Abi>
struct MaskTraits<std::experimental::simd_mask<Real, Abi>, void> {
  using M = std::experimental::simd_mask<Real, Abi>;
  static bool any(const M& m) noexcept { return batch::simd::any(m); }
  static bool all(const M& m) noexcept { return batch::simd::all(m); }
  template <class F>
  static void for_each(const M& m, F&& f) noexcept {
    for (std::size_t l = 0; l < batch::simd::width<Real, Abi>; ++l)
      if (m[l]) f(l);
  }
};
}  // namespace lane
}  // namespace thmc
