// thmc: a minimal 3-vector for contact kernels (trivially copyable, host/device).
//
// Kernels use their own Vec3 so a host can store per-contact state as plain numbers and build the
// same code for CPU and GPU without a dependency; <thmc/eigen.hpp> converts to and from Eigen.
#pragma once

#include <cmath>

#include "thmc/config.hpp"

namespace thmc {

template <class Real>
struct Vec3 {
  Real x, y, z;

  THMC_HD constexpr Vec3& operator+=(const Vec3& o) noexcept { x += o.x; y += o.y; z += o.z; return *this; }
  THMC_HD constexpr Vec3& operator-=(const Vec3& o) noexcept { x -= o.x; y -= o.y; z -= o.z; return *this; }
  THMC_HD constexpr Vec3& operator*=(Real s) noexcept { x *= s; y *= s; z *= s; return *this; }
};

template <class Real> THMC_HD constexpr Vec3<Real> operator+(Vec3<Real> a, const Vec3<Real>& b) noexcept { return a += b; }
template <class Real> THMC_HD constexpr Vec3<Real> operator-(Vec3<Real> a, const Vec3<Real>& b) noexcept { return a -= b; }
template <class Real> THMC_HD constexpr Vec3<Real> operator-(const Vec3<Real>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class Real> THMC_HD constexpr Vec3<Real> operator*(Vec3<Real> a, Real s) noexcept { return a *= s; }
template <class Real> THMC_HD constexpr Vec3<Real> operator*(Real s, Vec3<Real> a) noexcept { return a *= s; }

template <class Real>
THMC_HD THMC_INLINE constexpr Real dot(const Vec3<Real>& a, const Vec3<Real>& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class Real>
THMC_HD THMC_INLINE constexpr Vec3<Real> cross(const Vec3<Real>& a, const Vec3<Real>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class Real>
THMC_HD inline Real norm(const Vec3<Real>& a) noexcept { return std::sqrt(dot(a, a)); }

/// Rotates v by the smallest rotation that takes unit vector `from` onto unit vector `to`
/// (Rodrigues' formula in the form free of the rotation angle:
///   v' = v + k x v + k x (k x v) / (1 + c),  k = from x to, c = from . to).
/// Exact (to rounding) for any angle short of pi; magnitude is preserved.
template <class Real>
THMC_HD inline Vec3<Real> rotate_onto(const Vec3<Real>& v, const Vec3<Real>& from, const Vec3<Real>& to) noexcept {
  const Vec3<Real> k = cross(from, to);
  const Real c = dot(from, to);
  const Vec3<Real> kv = cross(k, v);
  return v + kv + cross(k, kv) * (Real(1) / (Real(1) + c));
}

/// Rotates v about unit axis a by angle theta (rad), Rodrigues' formula.
template <class Real>
THMC_HD inline Vec3<Real> rotate_about(const Vec3<Real>& v, const Vec3<Real>& a, Real theta) noexcept {
  const Real c = std::cos(theta), s = std::sin(theta);
  return v * c + cross(a, v) * s + a * (dot(a, v) * (Real(1) - c));
}

}  // namespace thmc
