// thmc: critical time step of explicit (velocity Verlet / leapfrog) integration for spring contacts
// (docs/physics.md section 12).
//
// A contact couples the pair through four springs: normal k_n, shear k_s (acting at the contact
// point, so it also turns both spheres through their levers a_i, a_j), rolling k_r and twisting
// k_t. In the contact frame the mass-scaled stiffness of one pair splits into independent blocks:
// the normal translations (k_n), the twists about the normal (k_t), and, per tangential direction
// t, the translations along t with the rotations about n x t (shear and rolling). After removing
// its zero modes the last block is the 2 x 2 matrix
//   [ k_s S            sqrt(k_s k_r) C ]    S = 1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j
//   [ sqrt(k_s k_r) C  k_r R           ]    R = 1/I_i + 1/I_j,   C = a_i/I_i - a_j/I_j
// so the largest angular frequency of the pair is, exactly,
//   w_max^2 = max( k_n (1/m_i + 1/m_j),  lambda_max(2 x 2),  k_t R ),
// and velocity Verlet is stable for dt < 2 / w_max. The computed value is raised by a few units
// of rounding so that it never falls below the exact w_max^2 (the step never above dt_crit).
#pragma once

#include <cmath>
#include <limits>

#include "thmc/config.hpp"
#include "thmc/describe.hpp"

namespace thmc {

/// Total (particle + bond) stiffnesses of one contact.
template <class Real>
struct ContactStiffness {
  Real normal;    ///< N/m
  Real shear;     ///< N/m
  Real rolling;   ///< N m/rad
  Real twisting;  ///< N m/rad

  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"normal", "N/m", Mirror::keep, "normal stiffness"}, s.normal...);
    visit(FieldInfo{"shear", "N/m", Mirror::keep, "shear stiffness"}, s.shear...);
    visit(FieldInfo{"rolling", "N m/rad", Mirror::keep, "rolling stiffness"}, s.rolling...);
    visit(FieldInfo{"twisting", "N m/rad", Mirror::keep, "twisting stiffness"}, s.twisting...);
  }
};

/// Mass (kg), moment of inertia (kg m^2) and lever to the contact point (m) of one sphere.
template <class Real>
struct BodyInertia {
  Real mass;
  Real inertia;
  Real lever;
};

namespace detail {
/// Largest eigenvalue of the symmetric 2 x 2 matrix [[a, c], [c, b]], a, b >= 0 (no overflow of
/// the squares: hypot).
template <class Real>
THMC_HD inline Real largest_eigenvalue_2x2(Real a, Real b, Real c) noexcept {
  return (a + b) / Real(2) + std::hypot((a - b) / Real(2), c);
}

/// Factor that lifts a computed squared frequency above the exact one: the rounding of
/// pair_max_frequency_squared stays below 22 units in the last place of the result
/// (docs/physics.md section 12), 16 epsilon = 32 units.
template <class Real>
THMC_HD constexpr Real frequency_rounding_margin() noexcept {
  return Real(1) + Real(16) * std::numeric_limits<Real>::epsilon();
}
}  // namespace detail

/// Squared largest angular frequency (rad^2/s^2) of a pair joined by the springs k: the exact
/// largest eigenvalue of the pair's mass-scaled stiffness, rounded upwards (never below it).
template <class Real>
THMC_HD inline Real pair_max_frequency_squared(const ContactStiffness<Real>& k, const BodyInertia<Real>& i,
                                               const BodyInertia<Real>& j) noexcept {
  const Real inv_m = Real(1) / i.mass + Real(1) / j.mass;
  const Real inv_I = Real(1) / i.inertia + Real(1) / j.inertia;
  const Real normal = k.normal * inv_m;
  // Shear and rolling about one tangential axis (the 2 x 2 block above).
  const Real shear = k.shear * (inv_m + i.lever * i.lever / i.inertia + j.lever * j.lever / j.inertia);
  const Real rolling = k.rolling * inv_I;
  const Real coupling = std::sqrt(k.shear * k.rolling) * std::fabs(i.lever / i.inertia - j.lever / j.inertia);
  const Real tangential = detail::largest_eigenvalue_2x2(shear, rolling, coupling);
  const Real twisting = k.twisting * inv_I;
  return std::fmax(normal, std::fmax(tangential, twisting)) * detail::frequency_rounding_margin<Real>();
}

/// Critical time step 2 / w_max of one contact (s); +infinity for a contact without stiffness.
template <class Real>
THMC_HD inline Real pair_critical_time_step(const ContactStiffness<Real>& k, const BodyInertia<Real>& i,
                                            const BodyInertia<Real>& j) noexcept {
  const Real w2 = pair_max_frequency_squared(k, i, j);
  return w2 > Real(0) ? Real(2) / std::sqrt(w2) : Real(HUGE_VAL);
}

/// Factor by which viscous damping at ratio beta (c = 2 beta m w for a mode of frequency w, the
/// damping part's ContactLaw::damping_ratio) shortens the critical step of a leapfrog whose dashpot
/// reads v_(n-1/2): w dt <= 2 (sqrt(1 + beta^2) - beta), written without the cancellation
/// (docs/physics.md section 12). 1 for beta = 0.
template <class Real>
THMC_HD inline Real damped_step_factor(Real damping_ratio) noexcept {
  return Real(1) / (std::sqrt(Real(1) + damping_ratio * damping_ratio) + damping_ratio);
}

/// Critical time step of one contact with damping ratio beta (s): pair_critical_time_step times
/// damped_step_factor(beta).
template <class Real>
THMC_HD inline Real pair_critical_time_step(const ContactStiffness<Real>& k, const BodyInertia<Real>& i,
                                            const BodyInertia<Real>& j, Real damping_ratio) noexcept {
  return pair_critical_time_step(k, i, j) * damped_step_factor(damping_ratio);
}

/// Per-particle bound for a particle with many contacts: add() every contact, then
/// critical_time_step(). Block Gershgorin on the mass-scaled stiffness matrix (6x6 blocks per
/// sphere): w_max^2 <= max_i [ sum_c ||A_ii^c|| + ||A_ij^c|| ]. Within a contact the normal,
/// shear + rolling and twisting springs act on orthogonal subspaces, so each block norm is at most
/// the largest of the three (shear + rolling bounded by the sum of the two). Never below the exact
/// w_max^2 of the assembly, and looser than pair_critical_time_step for a single contact (the
/// ratio is measured in tests/contact/timestep_eigen_test.cpp).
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
  /// 2 / sqrt(row sum) (s), the row sum raised by the rounding margin; +infinity without contacts.
  THMC_HD Real critical_time_step() const noexcept {
    return row_sum > Real(0) ? Real(2) / std::sqrt(row_sum * detail::frequency_rounding_margin<Real>())
                             : Real(HUGE_VAL);
  }
  /// The same with damping ratio beta (damped_step_factor).
  THMC_HD Real critical_time_step(Real damping_ratio) const noexcept {
    return critical_time_step() * damped_step_factor(damping_ratio);
  }
};

}  // namespace thmc
