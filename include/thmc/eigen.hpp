// thmc: conversions between thmc::Vec3 and Eigen 3-vectors, for hosts that keep their particle
// data in Eigen types. Optional: include it only where Eigen is available (not part of the
// umbrella headers).
#pragma once

#include <Eigen/Core>

#include "thmc/config.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

template <class Real>
THMC_HD inline Eigen::Matrix<Real, 3, 1> to_eigen(const Vec3<Real>& v) noexcept {
  return Eigen::Matrix<Real, 3, 1>(v.x, v.y, v.z);
}

template <class Derived>
THMC_HD inline Vec3<typename Derived::Scalar> from_eigen(const Eigen::MatrixBase<Derived>& v) noexcept {
  static_assert(Derived::SizeAtCompileTime == 3, "thmc::from_eigen needs a 3-vector");
  return {v(0), v(1), v(2)};
}

/// PairKinematics from Eigen positions (m), velocities (m/s), angular velocities (rad/s) and radii (m).
template <class Real>
THMC_HD inline PairKinematics<Real> pair_kinematics(
    const Eigen::Matrix<Real, 3, 1>& position_i, const Eigen::Matrix<Real, 3, 1>& position_j,
    const Eigen::Matrix<Real, 3, 1>& velocity_i, const Eigen::Matrix<Real, 3, 1>& velocity_j,
    const Eigen::Matrix<Real, 3, 1>& angular_velocity_i, const Eigen::Matrix<Real, 3, 1>& angular_velocity_j,
    Real radius_i, Real radius_j) noexcept {
  return {from_eigen(position_i), from_eigen(position_j), from_eigen(velocity_i), from_eigen(velocity_j),
          from_eigen(angular_velocity_i), from_eigen(angular_velocity_j), radius_i, radius_j};
}

}  // namespace thmc
