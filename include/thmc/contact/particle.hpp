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

/// One step of the sliders shared by the particle parts (Table 2, top): incremental shear,
/// rolling and twisting springs with stiffnesses k, capped by friction, rolling and twisting
/// limits at normal force `normal_force`, in the lanes that touch (the others are reset). Some
/// lane touches (for one lane: it does). Reads every field of old before writing it in s.
template <class Params, class L, bool Rolling, bool Twisting, class M>
THMC_HD THMC_INLINE void step_particle_sliders(const Params& p, const ParticleSlice<L, Rolling, Twisting>& old,
                                          ParticleSlice<L, Rolling, Twisting>& s, const ContactStep<L>& c,
                                          const L& normal_force, const ParticleStiffness<L>& k, const M& touching,
                                          ContactSums<L>& sums) noexcept {
  const ContactFrame<L>& f = c.frame;
  // A block touching in every lane (the common case) takes no selects.
  const bool all_touching = lane::width<L> == 1 || lane::all(touching);
  const Vec3<L> zero = lane::zero3<L>();
  const Vec3<L> shear = cap_magnitude(rotate_history(c.rotation, old.particle_shear_force) -
                                          f.tangential_velocity * (k.shear * c.dt),
                                      sliding_limit(p, normal_force), touching);
  if (all_touching) {
    s.particle_shear_force = shear;
    sums.shear_i = shear;
    sums.particle_force_i = f.normal * (-normal_force) + shear;
  } else {
    s.particle_shear_force = lane::select(touching, shear, zero);
    sums.shear_i = s.particle_shear_force;
    sums.particle_force_i = lane::select(touching, f.normal * (-normal_force) + shear, zero);
  }
  if constexpr (Rolling) {
    const Vec3<L> m = cap_magnitude(
        rotate_history(c.rotation, old.particle_rolling_moment) - f.rolling_rate * (k.rolling * c.dt),
        rolling_limit(p, normal_force, k.contact_radius), touching);
    if (all_touching)
      s.particle_rolling_moment = m;
    else
      s.particle_rolling_moment = lane::select(touching, m, zero);
    sums.moment_i += s.particle_rolling_moment;
  }
  if constexpr (Twisting) {
    const L t = cap_magnitude(old.particle_twisting_moment - k.twisting * f.twisting_rate * c.dt,
                              twisting_limit(p, normal_force, k.contact_radius));
    if (all_touching)
      s.particle_twisting_moment = t;
    else
      s.particle_twisting_moment = lane::select(touching, t, L(0));
    sums.moment_i += f.normal * s.particle_twisting_moment;
  }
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
  template <class Params, class L>
  THMC_HD THMC_INLINE static ParticleContact<L> step(const Params& params, const StateOf<L>& old, StateOf<L>& s,
                                                     const ContactStep<L>& c, ContactSums<L>& sums) noexcept {
    const auto touching = c.frame.gap < L(0);
    if (lane::none(touching)) {
      detail::reset_particle_sliders(s);
      return {touching, L(0), L(0)};
    }
    const ParticleStiffness<L> k = particle_stiffness(params.particle, c.radius_i, c.radius_j);
    detail::step_particle_sliders(params.particle, old, s, c, k.normal * (-c.frame.gap), k, touching, sums);
    return {touching, k.normal, k.shear};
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
