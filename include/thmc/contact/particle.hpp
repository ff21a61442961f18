// thmc: the particle (unbonded) part of the contact law, Jiang, Shen & Wang (2015)
// (paper Table 2, top; docs/physics.md section 2). Normal force positive in compression.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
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
template <class Real>
THMC_HD inline Real common_radius(Real radius_i, Real radius_j) noexcept {
  return Real(2) * radius_i * radius_j / (radius_i + radius_j);
}

/// Table 2, top: K_np = 2 E_p R, K_sp = K_np / xi, K_rp = 0.25 K_np R_c^2, K_tp = 0.5 K_sp R_c^2.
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

/// Shear-force cap mu F_n,p (Table 2). Params: any particle parameters with `friction`.
template <class Params, class Real>
THMC_HD inline Real sliding_limit(const Params& p, Real normal_force) noexcept {
  return p.friction * normal_force;
}
/// Rolling-moment cap 0.25 zeta_c F_n,p R_c (Table 2).
template <class Params, class Real>
THMC_HD inline Real rolling_limit(const Params& p, Real normal_force, Real contact_radius) noexcept {
  return Real(0.25) * p.crushing_coefficient * normal_force * contact_radius;
}
/// Twisting-moment cap 0.65 mu F_n,p R_c (Table 2).
template <class Params, class Real>
THMC_HD inline Real twisting_limit(const Params& p, Real normal_force, Real contact_radius) noexcept {
  return Real(0.65) * p.friction * normal_force * contact_radius;
}

namespace detail {
// The particle part's optional slices, empty when switched off (empty bases take no space).
template <class Real, bool On> struct ParticleRolling { Vec3<Real> particle_rolling_moment; };
template <class Real> struct ParticleRolling<Real, false> {};
template <class Real, bool On> struct ParticleTwisting { Real particle_twisting_moment; };
template <class Real> struct ParticleTwisting<Real, false> {};

/// The state slice shared by the particle parts: shear force and, when on, rolling and twisting
/// moments on i (all reset when the spheres separate).
template <class Real, bool Rolling, bool Twisting>
struct ParticleSlice : ParticleRolling<Real, Rolling>, ParticleTwisting<Real, Twisting> {
  Vec3<Real> particle_shear_force;  ///< F_s,p on i (N)

  template <class S, class V>
  static void visit_fields(S& s, V& visit) {
    visit(FieldInfo{"particle_shear_force", "N", Mirror::negate, "particle shear force on i"}, s.particle_shear_force);
    if constexpr (Rolling)
      visit(FieldInfo{"particle_rolling_moment", "N m", Mirror::negate, "particle rolling moment on i"},
            s.particle_rolling_moment);
    if constexpr (Twisting)
      visit(FieldInfo{"particle_twisting_moment", "N m", Mirror::keep, "particle twisting moment about the normal"},
            s.particle_twisting_moment);
  }
};

/// One step of the sliders shared by the particle parts (Table 2, top): incremental shear,
/// rolling and twisting springs with stiffnesses k, capped by friction, rolling and twisting
/// limits at normal force `normal_force`. Reads every field of old before writing it in s.
template <class Params, class Real, bool Rolling, bool Twisting>
THMC_HD inline void step_particle_sliders(const Params& p, const ParticleSlice<Real, Rolling, Twisting>& old,
                                          ParticleSlice<Real, Rolling, Twisting>& s, const ContactStep<Real>& c,
                                          Real normal_force, const ParticleStiffness<Real>& k, ContactSums<Real>& sums) noexcept {
  const ContactFrame<Real>& f = c.frame;
  s.particle_shear_force = cap_magnitude(rotate_history(c.rotation, old.particle_shear_force) -
                                             f.tangential_velocity * (k.shear * c.dt),
                                         sliding_limit(p, normal_force));
  sums.shear_i = s.particle_shear_force;
  sums.particle_force_i = f.normal * (-normal_force) + sums.shear_i;
  if constexpr (Rolling) {
    s.particle_rolling_moment = cap_magnitude(
        rotate_history(c.rotation, old.particle_rolling_moment) - f.rolling_rate * (k.rolling * c.dt),
        rolling_limit(p, normal_force, k.contact_radius));
    sums.moment_i += s.particle_rolling_moment;
  }
  if constexpr (Twisting) {
    s.particle_twisting_moment = cap_magnitude(old.particle_twisting_moment - k.twisting * f.twisting_rate * c.dt,
                                               twisting_limit(p, normal_force, k.contact_radius));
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
template <class Real, bool Rolling, bool Twisting>
THMC_HD inline void reset_particle_sliders(ParticleSlice<Real, Rolling, Twisting>& s) noexcept {
  s.particle_shear_force = Vec3<Real>{};
  if constexpr (Rolling) s.particle_rolling_moment = Vec3<Real>{};
  if constexpr (Twisting) s.particle_twisting_moment = Real(0);
}
}  // namespace detail

/// The particle part of Table 2 (Jiang, Shen & Wang 2015): linear normal spring K_np (-g), and
/// incremental shear, rolling and twisting springs capped by friction, rolling and twisting
/// limits. Acts only while the spheres overlap (g < 0).
template <class Real, bool Rolling = true, bool Twisting = true>
struct LinearParticle {
  using Parameters = ParticleParameters<Real>;
  using State = detail::ParticleSlice<Real, Rolling, Twisting>;
  static constexpr bool has_rolling = Rolling;
  static constexpr bool has_twisting = Twisting;

  template <class Params>
  THMC_HD static void step(const Params& params, const State& old, State& s, const ContactStep<Real>& c,
                           ContactSums<Real>& sums) noexcept {
    if (c.frame.gap < Real(0)) {
      const ParticleStiffness<Real> k = particle_stiffness(params.particle, c.radius_i, c.radius_j);
      detail::step_particle_sliders(params.particle, old, s, c, k.normal * (-c.frame.gap), k, sums);
    } else {
      detail::reset_particle_sliders(s);
    }
  }

  template <class Params>
  THMC_HD static void add_stiffness(const Params& params, const State&, Real radius_i, Real radius_j, Real gap,
                                    ContactStiffness<Real>& k) noexcept {
    if (gap < Real(0))
      detail::add_particle_stiffness<Rolling, Twisting>(particle_stiffness(params.particle, radius_i, radius_j), k);
  }
};

}  // namespace thmc
