// thmc: the "lane" a kernel is written over. Every part of the contact law is written once against
// the operations below, with L its lane type: a plain Real (one contact, the scalar law) or a SIMD
// pack of W contacts (thmc/batch/simd.hpp specialises LaneTraits for it). As in Eigen's packet
// math, the scalar is the one-lane case: a comparison gives a bool, select is `?:`, any and all
// are the bool itself, so the one-lane instance keeps the branches of plain scalar code.
//
//   template <class L> L f(L x) { return lane::select(x < L(0), -x, x * L(2)); }
//
// This header names no vector library: the scalar path builds with any compiler, nvcc included.
#pragma once

#include <cmath>
#include <cstddef>

#include "thmc/config.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {
namespace lane {

/// The operations of lane type L. This primary template is the one-lane case (L a floating-point
/// type); thmc/batch/simd.hpp specialises it for SIMD packs.
template <class L, class = void>
struct LaneTraits {
  using scalar = L;  ///< the real type of one lane
  using mask = bool;  ///< what a comparison of two L gives
  static constexpr std::size_t width = 1;
  /// Storage of an integer or enum field over the lanes (one value for one lane).
  template <class T>
  using code = T;

  THMC_HD static L select(bool m, const L& a, const L& b) noexcept { return m ? a : b; }
  THMC_HD static L sqrt(const L& x) noexcept { return std::sqrt(x); }
  THMC_HD static L fabs(const L& x) noexcept { return std::fabs(x); }
  THMC_HD static L copysign(const L& magnitude, const L& sign) noexcept { return std::copysign(magnitude, sign); }
  THMC_HD static scalar get(const L& v, std::size_t) noexcept { return v; }
  THMC_HD static void set(L& v, std::size_t, scalar x) noexcept { v = x; }
  template <class T>
  THMC_HD static T& code_at(T& c, std::size_t) noexcept { return c; }
  template <class T>
  THMC_HD static const T& code_at(const T& c, std::size_t) noexcept { return c; }
  /// Lane mask of the lanes whose code equals `value`.
  template <class T>
  THMC_HD static bool equal(const T& c, T value) noexcept { return c == value; }
};

/// The operations of a mask type (bool for one lane).
template <class M, class = void>
struct MaskTraits {
  THMC_HD static bool any(bool m) noexcept { return m; }
  THMC_HD static bool all(bool m) noexcept { return m; }
  template <class F>
  THMC_HD static void for_each(bool m, F&& f) noexcept {
    if (m) f(std::size_t(0));
  }
};

template <class L>
using scalar_t = typename LaneTraits<L>::scalar;
template <class L>
using mask_t = typename LaneTraits<L>::mask;
template <class L, class T>
using code_t = typename LaneTraits<L>::template code<T>;
template <class L>
inline constexpr std::size_t width = LaneTraits<L>::width;

/// m ? a : b, lane by lane.
template <class L, class M>
THMC_HD THMC_INLINE L select(const M& m, const L& a, const L& b) noexcept {
  return LaneTraits<L>::select(m, a, b);
}
template <class L, class M>
THMC_HD THMC_INLINE Vec3<L> select(const M& m, const Vec3<L>& a, const Vec3<L>& b) noexcept {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
/// True if m holds in some lane / in every lane / in none.
template <class M>
THMC_HD inline bool any(const M& m) noexcept { return MaskTraits<M>::any(m); }
template <class M>
THMC_HD inline bool all(const M& m) noexcept { return MaskTraits<M>::all(m); }
template <class M>
THMC_HD inline bool none(const M& m) noexcept { return !MaskTraits<M>::any(m); }
/// Calls f(l) for every lane l in which m holds (the rare per-lane work: std::sin, eq. 5's mode).
template <class M, class F>
THMC_HD inline void for_each_lane(const M& m, F&& f) noexcept {
  MaskTraits<M>::for_each(m, f);
}

template <class L>
THMC_HD inline L sqrt(const L& x) noexcept { return LaneTraits<L>::sqrt(x); }
template <class L>
THMC_HD inline L fabs(const L& x) noexcept { return LaneTraits<L>::fabs(x); }
template <class L>
THMC_HD inline L copysign(const L& magnitude, const L& sign) noexcept { return LaneTraits<L>::copysign(magnitude, sign); }

/// Lane l of v (v itself for one lane), and its assignment.
template <class L>
THMC_HD inline scalar_t<L> get(const L& v, std::size_t l) noexcept { return LaneTraits<L>::get(v, l); }
template <class L>
THMC_HD inline void set(L& v, std::size_t l, scalar_t<L> x) noexcept { LaneTraits<L>::set(v, l, x); }
/// Lane l of an integer or enum field stored as code_t<L, T>.
template <class L, class C>
THMC_HD inline auto& code_at(C& c, std::size_t l) noexcept { return LaneTraits<L>::code_at(c, l); }
/// The lanes whose code equals value.
template <class L, class C, class T>
THMC_HD inline mask_t<L> equal(const C& c, T value) noexcept { return LaneTraits<L>::equal(c, value); }

/// The zero vector over L.
template <class L>
THMC_HD inline Vec3<L> zero3() noexcept { return {L(0), L(0), L(0)}; }

}  // namespace lane
}  // namespace thmc
