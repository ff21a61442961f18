// thmc: the particle (unbonded) part of the contact law, Jiang, Shen & Wang (2015)
// (paper Table 2, top; docs/physics.md section 2). Normal force positive in compression.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/damping.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/math/lane.hpp"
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

template <class Real>
struct ParameterTable<ParticleParameters<Real>> {
  static constexpr const char* prefix = "particle.";
  static constexpr auto table() {
    using P = ParticleParameters<Real>;
    return std::array<ParameterInfo<P, Real>, 5>{{
        {"youngs_modulus", &P::youngs_modulus, "Pa", positive<Real>(), "E_p, grain Young's modulus: K_np = 2 E_p R"},
        {"stiffness_ratio", &P::stiffness_ratio, "", positive<Real>(), "xi = K_np / K_sp"},
        {"rolling_coefficient", &P::rolling_coefficient, "", {Real(0), Real(1), true, false},
         "beta: contact-area radius R_c = beta R"},
        {"crushing_coefficient", &P::crushing_coefficient, "", non_negative<Real>(),
         "zeta_c, local asperity crushing (4 = not considered)"},
        {"friction", &P::friction, "", non_negative<Real>(), "mu, inter-particle friction coefficient"},
    }};
  }
};

/// Validates once, naming the offending field. Kernels trust validated parameters.
template <class Real>
void validate(const ParticleParameters<Real>& p) {
  validate_table(p);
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

/// R = 2 r_i r_j / (r_i + r_j), the common radius of the particle part (docs/physics.md section 2).
/// (L: Real, or a SIMD pack of W contacts, thmc/math/lane.hpp; so for every function here.)
template <class L>
THMC_HD THMC_INLINE L common_radius(const L& radius_i, const L& radius_j) noexcept {
  return L(2) * radius_i * radius_j / (radius_i + radius_j);
}

/// Table 2, top: K_np = 2 E_p R, K_sp = K_np / xi, K_rp = 0.25 K_np R_c^2, K_tp = 0.5 K_sp R_c^2.
template <class L>
THMC_HD THMC_INLINE ParticleStiffness<L> particle_stiffness(const ParticleParameters<lane::scalar_t<L>>& p,
                                                       const L& radius_i, const L& radius_j) noexcept {
  using Real = lane::scalar_t<L>;
  const L R = common_radius(radius_i, radius_j);
  const L Rc = L(p.rolling_coefficient) * R;
  const L kn = L(Real(2) * p.youngs_modulus) * R;
  const L ks = kn / L(p.stiffness_ratio);
  return {kn, ks, L(Real(0.25)) * kn * Rc * Rc, L(Real(0.5)) * ks * Rc * Rc, Rc};
}

/// Checked particle_stiffness: radii > 0, every result finite (radii near the largest double
/// overflow K_np = 2 E_p R). The parameters are validated once, by validate(params).
template <class Real>
ParticleStiffness<Real> checked_particle_stiffness(const ParticleParameters<Real>& p, Real radius_i, Real radius_j) {
  detail::require_positive("radius_i", radius_i, "m");
  detail::require_positive("radius_j", radius_j, "m");
  const ParticleStiffness<Real> k = particle_stiffness(p, radius_i, radius_j);
  return {detail::finite_result("particle_stiffness (normal)", k.normal),
          detail::finite_result("particle_stiffness (shear)", k.shear),
          detail::finite_result("particle_stiffness (rolling)", k.rolling),
          detail::finite_result("particle_stiffness (twisting)", k.twisting),
          detail::finite_result("particle_stiffness (contact_radius)", k.contact_radius)};
}

/// Scales v so that |v| <= cap (Coulomb-type slider), in the lanes of `active` (the others'
/// results are left to the caller to drop). cap >= 0. A block with no active lane at its cap
/// (the usual case: no sliding) skips the division and the root.
template <class L, class M>
THMC_HD THMC_INLINE Vec3<L> cap_magnitude(const Vec3<L>& v, const L& cap, const M& active) noexcept {
  const L v2 = dot(v, v);
  const auto under = v2 <= cap * cap;
  if (lane::all(under || !active)) return v;
  return lane::select(under, v, v * (cap / lane::sqrt(v2)));
}
template <class L>
THMC_HD inline Vec3<L> cap_magnitude(const Vec3<L>& v, const L& cap) noexcept {
  return cap_magnitude(v, cap, lane::mask_t<L>(true));
}
template <class L>
THMC_HD inline L cap_magnitude(const L& v, const L& cap) noexcept {
  return lane::select(lane::fabs(v) <= cap, v, lane::copysign(cap, v));
}

/// Shear-force cap mu F_n,p (Table 2). Params: any particle parameters with `friction`.
template <class Params, class L>
THMC_HD inline L sliding_limit(const Params& p, const L& normal_force) noexcept {
  return L(p.friction) * normal_force;
}
/// Rolling-moment cap 0.25 zeta_c F_n,p R_c (Table 2).
template <class Params, class L>
THMC_HD inline L rolling_limit(const Params& p, const L& normal_force, const L& contact_radius) noexcept {
  return L(lane::scalar_t<L>(0.25) * p.crushing_coefficient) * normal_force * contact_radius;
}
/// Twisting-moment cap 0.65 mu F_n,p R_c (Table 2).
template <class Params, class L>
THMC_HD inline L twisting_limit(const Params& p, const L& normal_force, const L& contact_radius) noexcept {
  return L(lane::scalar_t<L>(0.65) * p.friction) * normal_force * contact_radius;
}

namespace detail {
// The particle part's optional slices, empty when switched off (empty bases take no space).
template <class L, bool On> struct ParticleRolling { Vec3<L> particle_rolling_moment; };
template <class L> struct ParticleRolling<L, false> {};
template <class L, bool On> struct ParticleTwisting { L particle_twisting_moment; };
template <class L> struct ParticleTwisting<L, false> {};

/// The state slice shared by the particle parts: shear force and, when on, rolling and twisting
/// moments on i (all reset when the spheres separate).
template <class L, bool Rolling, bool Twisting>
struct ParticleSlice : ParticleRolling<L, Rolling>, ParticleTwisting<L, Twisting> {
  Vec3<L> particle_shear_force;  ///< F_s,p on i (N)

  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"particle_shear_force", "N", Mirror::negate, "particle shear force on i"},
          s.particle_shear_force...);
    if constexpr (Rolling)
      visit(FieldInfo{"particle_rolling_moment", "N m", Mirror::negate, "particle rolling moment on i"},
            s.particle_rolling_moment...);
    if constexpr (Twisting)
      visit(FieldInfo{"particle_twisting_moment", "N m", Mirror::keep, "particle twisting moment about the normal"},
            s.particle_twisting_moment...);
  }
};

/// In a lane that parts: the stored energy 1/2 |R F_old|^2 / k_old less the trapezoid work
/// R F_old . du / 2 of the step (du the increment of the spring's displacement; section 16).
template <class L, class X>
THMC_HD THMC_INLINE L parting_dissipation(const X& old_rotated, const L& k_old, const X& du) noexcept {
  return spring_energy(old_rotated, k_old) - inner(old_rotated, du) * L(lane::scalar_t<L>(0.5));
}
/// What a slider dissipates in a step (section 16): in the lanes that touch, the slip
/// (R F_old + F) . (F_trial - F) / (2 k), 0 unless at the cap (a block with no lane at its cap
/// skips the division); in the lanes that part, parting_dissipation. With a stiffness that follows
/// the overlap (k_old given, the last step's), the change of 1/2 |R F_old|^2 / k from k_old to k
/// goes to `stiffness_change`. X: Vec3 or L.
template <class L, class X, class M>
THMC_HD THMC_INLINE L slider_dissipation(const X& old_rotated, const X& trial, const X& now, const L& k,
                                         const L* k_old, const M& touching, bool all_touching, const X& du,
                                         L& stiffness_change) noexcept {
  L d(0);
  const auto slipping = touching && differs(trial, now);
  if (lane::any(slipping)) d = lane::select(slipping, slip_dissipation(old_rotated, trial, now, k), L(0));
  if (k_old)
    stiffness_change +=
        lane::select(touching, spring_energy(old_rotated, k) - spring_energy(old_rotated, *k_old), L(0));
  if (!all_touching) d = lane::select(touching, d, parting_dissipation(old_rotated, k_old ? *k_old : k, du));
  return d;
}

/// The lanes whose sliders hold a force or moment: those whose energy is lost when the spheres
/// part. (Not the last gap: a bond created on a touching contact clears the stored frame and keeps
/// the sliders.)
template <class L, bool Rolling, bool Twisting>
THMC_HD THMC_INLINE auto sliders_loaded(const ParticleSlice<L, Rolling, Twisting>& s) noexcept {
  auto loaded = differs(s.particle_shear_force, lane::zero3<L>());
  if constexpr (Rolling) loaded = loaded || differs(s.particle_rolling_moment, lane::zero3<L>());
  if constexpr (Twisting) loaded = loaded || differs(s.particle_twisting_moment, L(0));
  return loaded;
}

/// The sliders' energy in the lanes that part while the others are apart too (the particle part's
/// early return; see slider_dissipation).
template <class L, bool Rolling, bool Twisting, class Sums>
THMC_HD THMC_INLINE void part_sliders_energy(const ParticleSlice<L, Rolling, Twisting>& old, const ContactStep<L>& c,
                                             const ParticleStiffness<L>& k_old, Sums& sums) noexcept {
  const ContactFrame<L>& f = c.frame;
  sums.energy.sliding += parting_dissipation(rotate_history(c.rotation, old.particle_shear_force), k_old.shear,
                                             f.tangential_velocity * c.dt);
  if constexpr (Rolling)
    sums.energy.rolling += parting_dissipation(rotate_history(c.rotation, old.particle_rolling_moment),
                                               k_old.rolling, f.rolling_rate * c.dt);
  if constexpr (Twisting)
    sums.energy.twisting += parting_dissipation(old.particle_twisting_moment, k_old.twisting, f.twisting_rate * c.dt);
}

/// One step of the sliders shared by the particle parts (Table 2, top): incremental shear,
/// rolling and twisting springs with stiffnesses k, capped by friction, rolling and twisting
/// limits at normal force `normal_force`, in the lanes that touch (the others are reset). Some
/// lane touches (for one lane: it does). Reads every field of old before writing it in s.
/// With the energy budget, k_old is the stiffness at the last step's overlap, for a grain law
/// whose stiffnesses follow the overlap (nullptr: the same as k; section 16).
template <class Params, class L, bool Rolling, bool Twisting, class M, class Sums>
THMC_HD THMC_INLINE void step_particle_sliders(const Params& p, const ParticleSlice<L, Rolling, Twisting>& old,
                                          ParticleSlice<L, Rolling, Twisting>& s, const ContactStep<L>& c,
                                          const L& normal_force, const ParticleStiffness<L>& k, const M& touching,
                                          Sums& sums, const ParticleStiffness<L>* k_old = nullptr) noexcept {
  const ContactFrame<L>& f = c.frame;
  // A block touching in every lane (the common case) takes no selects.
  const bool all_touching = lane::width<L> == 1 || lane::all(touching);
  const Vec3<L> zero = lane::zero3<L>();
  const Vec3<L> old_shear = rotate_history(c.rotation, old.particle_shear_force);
  const Vec3<L> trial_shear = old_shear - f.tangential_velocity * (k.shear * c.dt);
  const Vec3<L> shear = cap_magnitude(trial_shear, sliding_limit(p, normal_force), touching);
  if (all_touching) {
    s.particle_shear_force = shear;
    sums.shear_i = shear;
    sums.particle_force_i = f.normal * (-normal_force) + shear;
  } else {
    s.particle_shear_force = lane::select(touching, shear, zero);
    sums.shear_i = s.particle_shear_force;
    sums.particle_force_i = lane::select(touching, f.normal * (-normal_force) + shear, zero);
  }
  if constexpr (Sums::energy_budget)
    sums.energy.sliding += slider_dissipation(old_shear, trial_shear, shear, k.shear, k_old ? &k_old->shear : nullptr,
                                              touching, all_touching, f.tangential_velocity * c.dt,
                                              sums.energy.stiffness_change);
  if constexpr (Rolling) {
    const Vec3<L> old_rolling = rotate_history(c.rotation, old.particle_rolling_moment);
    const Vec3<L> trial = old_rolling - f.rolling_rate * (k.rolling * c.dt);
    const Vec3<L> m = cap_magnitude(trial, rolling_limit(p, normal_force, k.contact_radius), touching);
    if (all_touching)
      s.particle_rolling_moment = m;
    else
      s.particle_rolling_moment = lane::select(touching, m, zero);
    sums.moment_i += s.particle_rolling_moment;
    if constexpr (Sums::energy_budget)
      sums.energy.rolling += slider_dissipation(old_rolling, trial, m, k.rolling, k_old ? &k_old->rolling : nullptr,
                                                touching, all_touching, f.rolling_rate * c.dt,
                                                sums.energy.stiffness_change);
  }
  if constexpr (Twisting) {
    const L old_twisting = old.particle_twisting_moment;  // (old may be s: read before s is written)
    const L trial = old_twisting - k.twisting * f.twisting_rate * c.dt;
    const L t = cap_magnitude(trial, twisting_limit(p, normal_force, k.contact_radius));
    if (all_touching)
      s.particle_twisting_moment = t;
    else
      s.particle_twisting_moment = lane::select(touching, t, L(0));
    sums.moment_i += f.normal * s.particle_twisting_moment;
    if constexpr (Sums::energy_budget)
      sums.energy.twisting += slider_dissipation(old_twisting, trial, t, k.twisting,
                                                 k_old ? &k_old->twisting : nullptr, touching, all_touching,
                                                 f.twisting_rate * c.dt, sums.energy.stiffness_change);
  }
}

/// The energy stored in the sliders of a state (J), with stiffnesses k.
template <bool Rolling, bool Twisting, class Real>
THMC_HD inline void add_slider_energy(const ParticleSlice<Real, Rolling, Twisting>& s,
                                      const ParticleStiffness<Real>& k, StoredEnergy<Real>& e) noexcept {
  e.particle_shear += spring_energy(s.particle_shear_force, k.shear);
  if constexpr (Rolling) e.particle_rolling += spring_energy(s.particle_rolling_moment, k.rolling);
  if constexpr (Twisting) e.particle_twisting += spring_energy(s.particle_twisting_moment, k.twisting);
}

/// Adds the particle part's stiffnesses p (those compiled in) to the contact's k.
template <bool Rolling, bool Twisting, class Real>
THMC_HD inline void add_particle_stiffness(const ParticleStiffness<Real>& p, ContactStiffness<Real>& k) noexcept {
  k.normal += p.normal;
  k.shear += p.shear;
  if constexpr (Rolling) k.rolling += p.rolling;
  if constexpr (Twisting) k.twisting += p.twisting;
}

/// Separated spheres: the particle part carries no force and forgets its history.
template <class L, bool Rolling, bool Twisting>
THMC_HD THMC_INLINE void reset_particle_sliders(ParticleSlice<L, Rolling, Twisting>& s) noexcept {
  s.particle_shear_force = lane::zero3<L>();
  if constexpr (Rolling) s.particle_rolling_moment = lane::zero3<L>();
  if constexpr (Twisting) s.particle_twisting_moment = L(0);
}
}  // namespace detail

/// The particle part of Table 2 (Jiang, Shen & Wang 2015): linear normal spring K_np (-g), and
/// incremental shear, rolling and twisting springs capped by friction, rolling and twisting
/// limits. Acts only while the spheres overlap (g < 0).
template <class Real, bool Rolling = true, bool Twisting = true>
struct LinearParticle {
  using Parameters = ParticleParameters<Real>;
  template <class L>
  using StateOf = detail::ParticleSlice<L, Rolling, Twisting>;
  using State = StateOf<Real>;
  static constexpr bool has_rolling = Rolling;
  static constexpr bool has_twisting = Twisting;

  /// One step over lanes L; reports the lanes that touch and their stiffnesses.
  template <class Params, class L, class Sums>
  THMC_HD THMC_INLINE static ParticleContact<L> step(const Params& params, const StateOf<L>& old, StateOf<L>& s,
                                                     const ContactStep<L>& c, Sums& sums) noexcept {
    const auto touching = c.frame.gap < L(0);
    if (lane::none(touching)) {
      if constexpr (Sums::energy_budget)
        if (lane::any(detail::sliders_loaded(old)))  // parting: the sliders' energy is lost
          detail::part_sliders_energy(old, c, particle_stiffness(params.particle, c.radius_i, c.radius_j), sums);
      detail::reset_particle_sliders(s);
      return {touching, L(0), L(0)};
    }
    const ParticleStiffness<L> k = particle_stiffness(params.particle, c.radius_i, c.radius_j);
    detail::step_particle_sliders(params.particle, old, s, c, k.normal * (-c.frame.gap), k, touching, sums);
    return {touching, k.normal, k.shear};
  }

  /// The energy stored in a state at gap g (m): 1/2 K_np g^2 while g < 0, and the sliders'.
  template <class Params>
  THMC_HD static void add_stored_energy(const Params& params, const State& s, Real radius_i, Real radius_j, Real gap,
                                        StoredEnergy<Real>& e) noexcept {
    if (!(gap < Real(0))) return;
    const ParticleStiffness<Real> k = particle_stiffness(params.particle, radius_i, radius_j);
    e.particle_normal += Real(0.5) * k.normal * gap * gap;
    detail::add_slider_energy(s, k, e);
  }

  /// gamma_n of the damping part (thmc/contact/damping.hpp) for restitution e in (0, 1]: a constant dashpot.
  static Real damping_coefficient(Real restitution) {
    detail::require_in_range("restitution", restitution, Real(0), Real(1), "", true);
    return unchecked::linear_damping_coefficient(restitution);
  }

  template <class Params>
  THMC_HD static void add_stiffness(const Params& params, const State&, Real radius_i, Real radius_j, Real gap,
                                    ContactStiffness<Real>& k) noexcept {
    if (gap < Real(0))
      detail::add_particle_stiffness<Rolling, Twisting>(particle_stiffness(params.particle, radius_i, radius_j), k);
  }
};

}  // namespace thmc
