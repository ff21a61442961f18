// thmc: the particle (unbonded) part of the contact law, Jiang, Shen & Wang (2015)
// (paper Table 2, top; PHYSICS.md section 2). Normal force positive in compression.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/error.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Material parameters of the grains (paper Table 3 defaults).
template <class Real>
struct ParticleParameters {
  Real youngs_modulus = Real(7e8);     ///< E_p (Pa)
  Real stiffness_ratio = Real(5);      ///< xi = K_np / K_sp (-)
  Real rolling_coefficient = Real(0.25);  ///< beta: contact-area radius R_c = beta R (-)
  Real crushing_coefficient = Real(4); ///< zeta_c, local asperity crushing (-); 4 = not considered
  Real friction = Real(0.5);           ///< mu, inter-particle friction coefficient (-)
};

/// Validates once, naming the offending field. Kernels trust validated parameters.
template <class Real>
void validate(const ParticleParameters<Real>& p) {
  detail::require_positive("particle.youngs_modulus", p.youngs_modulus, "Pa");
  detail::require_positive("particle.stiffness_ratio", p.stiffness_ratio, "");
  detail::require_positive("particle.rolling_coefficient", p.rolling_coefficient, "");
  detail::require_non_negative("particle.crushing_coefficient", p.crushing_coefficient, "");
  detail::require_non_negative("particle.friction", p.friction, "");
}

/// Stiffnesses and the contact-area radius of one particle contact (Table 2, top).
template <class Real>
struct ParticleStiffness {
  Real normal;      ///< K_np = 2 E_p R (N/m)
  Real shear;       ///< K_sp = K_np / xi (N/m)
  Real rolling;     ///< K_rp = 0.25 K_np R_c^2 (N m/rad)
  Real twisting;    ///< K_tp = 0.5 K_sp R_c^2 (N m/rad)
  Real contact_radius;  ///< R_c = beta R (m)
};

/// R = 2 r_i r_j / (r_i + r_j), the common radius of the particle part (PHYSICS.md section 2).
template <class Real>
THMC_HD inline Real common_radius(Real radius_i, Real radius_j) noexcept {
  return Real(2) * radius_i * radius_j / (radius_i + radius_j);
}

template <class Real>
THMC_HD inline ParticleStiffness<Real> particle_stiffness(const ParticleParameters<Real>& p, Real radius_i,
                                                          Real radius_j) noexcept {
  const Real R = common_radius(radius_i, radius_j);
  const Real Rc = p.rolling_coefficient * R;
  const Real kn = Real(2) * p.youngs_modulus * R;
  const Real ks = kn / p.stiffness_ratio;
  return {kn, ks, Real(0.25) * kn * Rc * Rc, Real(0.5) * ks * Rc * Rc, Rc};
}

/// Scales v so that |v| <= cap (Coulomb-type slider). cap >= 0.
template <class Real>
THMC_HD inline Vec3<Real> cap_magnitude(const Vec3<Real>& v, Real cap) noexcept {
  const Real v2 = dot(v, v);
  if (v2 <= cap * cap) return v;
  return v * (cap / std::sqrt(v2));
}
template <class Real>
THMC_HD inline Real cap_magnitude(Real v, Real cap) noexcept {
  return std::fabs(v) <= cap ? v : std::copysign(cap, v);
}

/// Shear-force cap mu F_n,p (Table 2).
template <class Real>
THMC_HD inline Real sliding_limit(const ParticleParameters<Real>& p, Real normal_force) noexcept {
  return p.friction * normal_force;
}
/// Rolling-moment cap 0.25 zeta_c F_n,p R_c (Table 2).
template <class Real>
THMC_HD inline Real rolling_limit(const ParticleParameters<Real>& p, Real normal_force, Real contact_radius) noexcept {
  return Real(0.25) * p.crushing_coefficient * normal_force * contact_radius;
}
/// Twisting-moment cap 0.65 mu F_n,p R_c (Table 2).
template <class Real>
THMC_HD inline Real twisting_limit(const ParticleParameters<Real>& p, Real normal_force, Real contact_radius) noexcept {
  return Real(0.65) * p.friction * normal_force * contact_radius;
}

}  // namespace thmc
