// thmc: a Hertz-Mindlin (no-slip) particle part (docs/physics.md section 13), an alternative to
// the linear grains of Table 2 for hosts that already use Hertzian contacts: the hydrate bond can
// be put on either (thmc::ContactModel<double, thmc::feature::full, thmc::HertzMindlinParticle>).
//
// For an overlap delta = -g > 0 between spheres of one material (E, nu):
//   E* = E / (2 (1 - nu^2)),  G* = E / (4 (2 - nu)(1 + nu)),  R* = r_i r_j / (r_i + r_j),  a = sqrt(R* delta)
//   F_n = 4/3 E* a delta,  k_n = dF_n/d delta = 2 E* a,  k_t = 8 G* a   (Mindlin, no slip)
// The tangential force is incremental with the current k_t, capped by mu F_n. Rolling and
// twisting follow Table 2 with these stiffnesses: K_r = 0.25 k_n R_c^2, K_t = 0.5 k_t R_c^2,
// R_c = beta 2 R*, caps 0.25 zeta_c F_n R_c and 0.65 mu F_n R_c.
#pragma once

#include <array>
#include <cmath>

#include "thmc/config.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Material of the grains for Hertz-Mindlin contacts (both spheres of one material).
template <class Real>
struct HertzMindlinParameters {
  Real youngs_modulus = Real(7e10);       ///< E (Pa), quartz-like
  Real poisson_ratio = Real(0.25);        ///< nu (-)
  Real rolling_coefficient = Real(0.25);  ///< beta: R_c = beta R, R = 2 R* (-)
  Real crushing_coefficient = Real(4);    ///< zeta_c of the rolling cap (-)
  Real friction = Real(0.5);              ///< mu (-)
};

template <class Real>
struct ParameterTable<HertzMindlinParameters<Real>> {
  static constexpr const char* prefix = "particle.";
  static constexpr auto table() {
    using P = HertzMindlinParameters<Real>;
    return std::array<ParameterInfo<P, Real>, 5>{{
        {"youngs_modulus", &P::youngs_modulus, "Pa", positive<Real>(), "E, Young's modulus of the grains"},
        {"poisson_ratio", &P::poisson_ratio, "", {Real(-1), Real(0.5), true, false}, "nu, Poisson ratio of the grains"},
        {"rolling_coefficient", &P::rolling_coefficient, "", {Real(0), Real(1), true, false},
         "beta: contact-area radius R_c = beta R"},
        {"crushing_coefficient", &P::crushing_coefficient, "", non_negative<Real>(), "zeta_c of the rolling cap"},
        {"friction", &P::friction, "", non_negative<Real>(), "mu, inter-particle friction coefficient"},
    }};
  }
};

template <class Real>
void validate(const HertzMindlinParameters<Real>& p) {
  validate_table(p);
}

/// Stiffnesses and forces of a Hertz-Mindlin contact at one overlap.
template <class Real>
struct HertzMindlinContact {
  Real normal_force;  ///< F_n = 4/3 E* sqrt(R*) delta^(3/2) (N)
  ParticleStiffness<Real> stiffness;  ///< tangent k_n = 2 E* a, k_t = 8 G* a, K_r, K_t, R_c
};

/// E* for two spheres of one material (Pa).
template <class Real>
THMC_HD inline Real hertz_effective_modulus(Real youngs_modulus, Real poisson_ratio) noexcept {
  return youngs_modulus / (Real(2) * (Real(1) - poisson_ratio * poisson_ratio));
}
/// G* for two spheres of one material (Pa).
template <class Real>
THMC_HD inline Real mindlin_effective_shear_modulus(Real youngs_modulus, Real poisson_ratio) noexcept {
  return youngs_modulus / (Real(4) * (Real(2) - poisson_ratio) * (Real(1) + poisson_ratio));
}

/// The contact at overlap delta > 0 (m) between radii r_i, r_j (m). (L: Real, or a SIMD pack of
/// W contacts, thmc/math/lane.hpp.)
template <class L>
THMC_HD THMC_INLINE HertzMindlinContact<L> hertz_mindlin_contact(const HertzMindlinParameters<lane::scalar_t<L>>& p,
                                                            const L& radius_i, const L& radius_j,
                                                            const L& overlap) noexcept {
  using Real = lane::scalar_t<L>;
  const L R = radius_i * radius_j / (radius_i + radius_j);  // R*
  const L a = lane::sqrt(R * overlap);                       // contact radius
  const Real E = hertz_effective_modulus(p.youngs_modulus, p.poisson_ratio);
  const Real G = mindlin_effective_shear_modulus(p.youngs_modulus, p.poisson_ratio);
  const L kn = L(Real(2) * E) * a;
  const L kt = L(Real(8) * G) * a;
  const L Rc = L(p.rolling_coefficient * Real(2)) * R;
  return {kn * overlap * L(Real(2) / Real(3)), {kn, kt, L(Real(0.25)) * kn * Rc * Rc, L(Real(0.5)) * kt * Rc * Rc, Rc}};
}

/// The particle part with Hertz normal and Mindlin (no-slip) tangential springs.
template <class Real, bool Rolling = true, bool Twisting = true>
struct HertzMindlinParticle {
  using Parameters = HertzMindlinParameters<Real>;
  template <class L>
  using StateOf = detail::ParticleSlice<L, Rolling, Twisting>;
  using State = StateOf<Real>;
  static constexpr bool has_rolling = Rolling;
  static constexpr bool has_twisting = Twisting;

  /// One step over lanes L; reports the lanes that touch and their tangent stiffnesses.
  template <class Params, class L, class Sums>
  THMC_HD THMC_INLINE static ParticleContact<L> step(const Params& params, const StateOf<L>& old, StateOf<L>& s,
                                                     const ContactStep<L>& c, Sums& sums) noexcept {
    const auto touching = c.frame.gap < L(0);
    // (The lanes apart take the root of a negative overlap: NaN, dropped by the parts' selects.)
    const auto at_last_step = [&] {  // the stiffness at the last step's overlap (energy budget)
      return hertz_mindlin_contact(params.particle, c.radius_i, c.radius_j, -(c.frame.gap + c.closing)).stiffness;
    };
    if (lane::none(touching)) {
      if constexpr (Sums::energy_budget)
        if (lane::any(detail::sliders_loaded(old))) detail::part_sliders_energy(old, c, at_last_step(), sums);
      detail::reset_particle_sliders(s);
      return {touching, L(0), L(0)};
    }
    const HertzMindlinContact<L> h = hertz_mindlin_contact(params.particle, c.radius_i, c.radius_j, -c.frame.gap);
    if constexpr (Sums::energy_budget) {
      const ParticleStiffness<L> before = at_last_step();
      detail::step_particle_sliders(params.particle, old, s, c, h.normal_force, h.stiffness, touching, sums, &before);
    } else {
      detail::step_particle_sliders(params.particle, old, s, c, h.normal_force, h.stiffness, touching, sums);
    }
    return {touching, h.stiffness.normal, h.stiffness.shear};
  }

  /// The energy stored in a state at gap g (m): 2/5 F_n delta while g < 0 (the Hertz potential),
  /// and the sliders' at the tangent stiffnesses of delta.
  template <class Params>
  THMC_HD static void add_stored_energy(const Params& params, const State& s, Real radius_i, Real radius_j, Real gap,
                                        StoredEnergy<Real>& e) noexcept {
    if (!(gap < Real(0))) return;
    const HertzMindlinContact<Real> h = hertz_mindlin_contact(params.particle, radius_i, radius_j, -gap);
    e.particle_normal += Real(0.4) * h.normal_force * -gap;
    detail::add_slider_energy(s, h.stiffness, e);
  }

  /// gamma_n of the damping part (thmc/contact/damping.hpp) for restitution e in [0.01, 1]: Tsuji's dashpot.
  static Real damping_coefficient(Real restitution) {
    detail::require_in_range("restitution", restitution, Real(0.01), Real(1), "");
    return unchecked::hertz_damping_coefficient(restitution);
  }

  template <class Params>
  THMC_HD static void add_stiffness(const Params& params, const State&, Real radius_i, Real radius_j, Real gap,
                                    ContactStiffness<Real>& k) noexcept {
    if (gap < Real(0))
      detail::add_particle_stiffness<Rolling, Twisting>(
          hertz_mindlin_contact(params.particle, radius_i, radius_j, -gap).stiffness, k);
  }
};

}  // namespace thmc
