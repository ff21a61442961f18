// thmc: critical time step of explicit (velocity Verlet / leapfrog) integration for spring contacts.
//
// A contact couples the pair through four springs: normal k_n, shear k_s (acting at the contact
// point, so it also turns both spheres through their levers), rolling k_r and twisting k_t.
// In the contact frame the normal mode is decoupled; shear and rolling both act about the
// tangential axes; twisting about the normal. The largest angular frequency is bounded by
//   w^2 <= max( k_n / mu,  k_s (1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j) + k_r (1/I_i + 1/I_j),
//               k_t (1/I_i + 1/I_j) )
// (the shear-rolling bound adds the two largest eigenvalues, an upper bound for their sum), and
// velocity Verlet is stable for dt < 2 / w_max.
#pragma once

#include <cmath>

#include "thmc/config.hpp"

namespace thmc {

/// Total (particle + bond) stiffnesses of one contact.
template <class Real>
struct ContactStiffness {
  Real normal;    ///< N/m
  Real shear;     ///< N/m
  Real rolling;   ///< N m/rad
  Real twisting;  ///< N m/rad
};

/// Mass (kg), moment of inertia (kg m^2) and lever to the contact point (m) of one sphere.
template <class Real>
struct BodyInertia {
  Real mass;
  Real inertia;
  Real lever;
};

/// Squared largest angular frequency (rad^2/s^2) of a pair joined by the springs k.
template <class Real>
THMC_HD inline Real pair_max_frequency_squared(const ContactStiffness<Real>& k, const BodyInertia<Real>& i,
                                               const BodyInertia<Real>& j) noexcept {
  const Real inv_m = Real(1) / i.mass + Real(1) / j.mass;
  const Real inv_I = Real(1) / i.inertia + Real(1) / j.inertia;
  const Real normal = k.normal * inv_m;
  const Real tangential =
      k.shear * (inv_m + i.lever * i.lever / i.inertia + j.lever * j.lever / j.inertia) + k.rolling * inv_I;
  const Real twisting = k.twisting * inv_I;
  return std::fmax(normal, std::fmax(tangential, twisting));
}

/// Critical time step 2 / w_max of one contact (s); +infinity for a contact without stiffness.
template <class Real>
THMC_HD inline Real pair_critical_time_step(const ContactStiffness<Real>& k, const BodyInertia<Real>& i,
                                            const BodyInertia<Real>& j) noexcept {
  const Real w2 = pair_max_frequency_squared(k, i, j);
  return w2 > Real(0) ? Real(2) / std::sqrt(w2) : Real(HUGE_VAL);
}

/// Per-particle bound for a particle with many contacts: add() every contact, then
/// critical_time_step(). Block Gershgorin on the mass-scaled stiffness matrix (6x6 blocks per
/// sphere): w_max^2 <= max_i [ sum_c ||A_ii^c|| + ||A_ij^c|| ]. Within a contact the normal,
/// shear + rolling and twisting springs act on orthogonal subspaces, so each block norm is the
/// largest of the three; the bound is exact for one contact between equal spheres.
template <class Real>
struct ParticleTimeStepBound {
  Real row_sum = Real(0);  ///< sum over contacts of ||A_ii|| + ||A_ij|| (1/s^2)

  /// Adds one contact between this particle (self) and neighbour `other`.
  THMC_HD void add(const ContactStiffness<Real>& k, const BodyInertia<Real>& self,
                   const BodyInertia<Real>& other) noexcept {
    const Real si = Real(1) / std::sqrt(self.mass), sj = Real(1) / std::sqrt(other.mass);
    const Real ri = Real(1) / std::sqrt(self.inertia), rj = Real(1) / std::sqrt(other.inertia);
    const Real gi = std::sqrt(si * si + self.lever * self.lever * ri * ri);    // shear direction, sphere i
    const Real gj = std::sqrt(sj * sj + other.lever * other.lever * rj * rj);  // shear direction, sphere j
    const Real diagonal = std::fmax(k.normal * si * si, std::fmax(k.shear * gi * gi + k.rolling * ri * ri,
                                                                   k.twisting * ri * ri));
    const Real coupling = std::fmax(k.normal * si * sj, std::fmax(k.shear * gi * gj + k.rolling * ri * rj,
                                                                   k.twisting * ri * rj));
    row_sum += diagonal + coupling;
  }
  /// 2 / sqrt(row sum) (s); +infinity without contacts.
  THMC_HD Real critical_time_step() const noexcept {
    return row_sum > Real(0) ? Real(2) / std::sqrt(row_sum) : Real(HUGE_VAL);
  }
};

}  // namespace thmc
