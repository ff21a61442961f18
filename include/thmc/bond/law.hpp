// thmc: the bonded contact law, particle part + bond part (paper eqs. 1-9, Table 2;
// PHYSICS.md sections 1, 2, 4, 5), composed at compile time.
//
//   using Model = thmc::ContactModel<double, thmc::feature::full>;
//   Model::State s{};                                  // a new, unbonded contact
//   s = Model::create_bond(s, bond_properties, E_b);   // at hydrate formation
//   auto r = Model::step(params, s, kinematics, dt, step_index);   // every step: pure
//   s = r.state;  apply r.forces
//   // or, in place on a host's state array (same result): forces = Model::update(params, s, ...)
//
// The per-contact State is a trivially copyable aggregate of plain numbers: a host keeps it in a
// flat array and writes it to restart files as bytes. Switched-off features are absent from it.
#pragma once

#include <cstdint>
#include <type_traits>

#include "thmc/bond/envelope.hpp"
#include "thmc/bond/properties.hpp"
#include "thmc/config.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/properties.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Compile-time features of a contact model (bit flags, combine with |).
namespace feature {
inline constexpr unsigned rolling = 1u;              ///< rolling resistance (particle and bond parts)
inline constexpr unsigned twisting = 2u;             ///< twisting resistance (particle and bond parts)
inline constexpr unsigned bond = 4u;                 ///< the hydrate bond part
inline constexpr unsigned environment_updates = 8u;  ///< bond properties may follow a changing T, P, w
inline constexpr unsigned particle_only = rolling | twisting;
inline constexpr unsigned full = rolling | twisting | bond;
inline constexpr unsigned all = full | environment_updates;
}  // namespace feature

enum class BondStatus : std::uint8_t { none = 0, intact = 1, broken = 2 };

/// Run-constant parameters of the contact law, validated once with validate().
template <class Real>
struct ContactParameters {
  ParticleParameters<Real> particle{};
  Real bond_poisson_ratio = Real(0.32);  ///< nu_b: K_sb = K_nb / (2 (1 + nu_b)), K_tb = K_rb / (1 + nu_b)
};

template <class Real>
void validate(const ContactParameters<Real>& p) {
  validate(p.particle);
  detail::require_finite("bond_poisson_ratio", p.bond_poisson_ratio, "");
  if (!(p.bond_poisson_ratio > Real(-1) && p.bond_poisson_ratio <= Real(0.5)))
    detail::throw_invalid("bond_poisson_ratio", p.bond_poisson_ratio, "", "must be in (-1, 0.5]");
}

/// Forces and torques of one contact. The force on j is -force_i.
template <class Real>
struct ContactForces {
  Vec3<Real> force_i;       ///< total force on i (N)
  Vec3<Real> bond_force_i;  ///< bond part of force_i (N), for the bond/grain stress split (eq. 25)
  Vec3<Real> torque_i;      ///< total torque on i (N m)
  Vec3<Real> torque_j;      ///< total torque on j (N m)
};

namespace detail {
// Optional parts of the state, empty when switched off (empty bases take no space).
template <class Real, bool On> struct ParticleRolling { Vec3<Real> particle_rolling_moment; };
template <class Real> struct ParticleRolling<Real, false> {};
template <class Real, bool On> struct ParticleTwisting { Real particle_twisting_moment; };
template <class Real> struct ParticleTwisting<Real, false> {};
template <class Real, bool On> struct BondRolling { Vec3<Real> bond_rolling_moment; };
template <class Real> struct BondRolling<Real, false> {};
template <class Real, bool On> struct BondTwisting { Real bond_twisting_moment; };
template <class Real> struct BondTwisting<Real, false> {};
template <class Real, bool On> struct BondModulus { Real bond_youngs_modulus; };  // Pa, current E_b
template <class Real> struct BondModulus<Real, false> {};

template <class Real, bool On> struct BondPart {};
template <class Real>
struct BondPart<Real, true> {
  BondProperties<Real> bond;
  Real bond_normal_force;            ///< F_n,b (N), compression > 0
  Vec3<Real> bond_shear_force;       ///< F_s,b on i (N)
  std::int64_t breakage_step;        ///< step at which the bond broke (-1 while intact or unbonded)
  BondStatus bond_status;
  FailureSide failure_side;          ///< valid when broken
  FailureTerm failure_term;          ///< valid when broken
};
}  // namespace detail

/// Per-contact state. Value-initialise (`State s{}`) for a new unbonded contact.
template <class Real, unsigned Features>
struct ContactState
    : detail::ParticleRolling<Real, (Features & feature::rolling) != 0>,
      detail::ParticleTwisting<Real, (Features & feature::twisting) != 0>,
      detail::BondPart<Real, (Features & feature::bond) != 0>,
      detail::BondRolling<Real, (Features & feature::bond) && (Features & feature::rolling)>,
      detail::BondTwisting<Real, (Features & feature::bond) && (Features & feature::twisting)>,
      detail::BondModulus<Real, (Features & feature::environment_updates) != 0> {
  Vec3<Real> normal;                 ///< contact normal at the last step (zero before the first)
  Vec3<Real> particle_shear_force;   ///< F_s,p on i (N)
};

template <class Real, unsigned Features = feature::full>
struct ContactModel {
  static_assert(std::is_floating_point_v<Real>, "thmc::ContactModel: Real must be a floating-point type");
  static_assert((Features & ~feature::all) == 0, "thmc::ContactModel: unknown feature bit");
  static_assert(!(Features & feature::environment_updates) || (Features & feature::bond),
                "thmc::ContactModel: feature::environment_updates needs feature::bond");

  static constexpr bool has_rolling = (Features & feature::rolling) != 0;
  static constexpr bool has_twisting = (Features & feature::twisting) != 0;
  static constexpr bool has_bond = (Features & feature::bond) != 0;
  static constexpr bool has_environment_updates = (Features & feature::environment_updates) != 0;

  using State = ContactState<Real, Features>;
  static_assert(std::is_trivially_copyable_v<State>,
                "thmc::ContactModel: State must stay a plain value");

  struct StepResult {
    ContactForces<Real> forces;
    State state;
  };

  /// One explicit step: old state in, forces and new state out. Pure and noexcept.
  /// The incremental springs advance by the kinematics' velocities over dt, so dt is the time since
  /// the previous call for this contact (leapfrog: x_n with v_{n-1/2}); pass dt = 0 for an initial
  /// force evaluation. step_index is recorded as the breakage step if the bond fails in this step.
  THMC_HD static StepResult step(const ContactParameters<Real>& params, const State& old,
                                 const PairKinematics<Real>& kin, Real dt, std::int64_t step_index) noexcept {
    StepResult r;
    r.state = old;
    r.forces = advance(params, old, kin, dt, step_index, r.state);
    return r;
  }

  /// The same step with the state updated in place (what a host with a flat state array calls):
  /// identical results to step(), without copying the unchanged parts of the state.
  THMC_HD static ContactForces<Real> update(const ContactParameters<Real>& params, State& state,
                                            const PairKinematics<Real>& kin, Real dt, std::int64_t step_index) noexcept {
    return advance(params, state, kin, dt, step_index, state);
  }

 private:
  // The step itself. `s` starts as a copy of `old` or is `old` itself: every field of old is read
  // before the same field of s is written.
  THMC_HD static ContactForces<Real> advance(const ContactParameters<Real>& params, const State& old,
                                             const PairKinematics<Real>& kin, Real dt, std::int64_t step_index,
                                             State& s) noexcept {
    ContactForces<Real> out;
    const ContactFrame<Real> f = contact_frame(kin);
    const Vec3<Real>& n = f.normal;
    const bool first = dot(old.normal, old.normal) == Real(0);
    const Vec3<Real> old_normal = first ? n : old.normal;
    s.normal = n;
    const HistoryRotation<Real> rot = history_rotation(old_normal, f, dt);

    // Particle part (Table 2 top): acts only while the spheres overlap; its history resets otherwise.
    Real particle_normal = Real(0);
    Vec3<Real> torque_i{};
    Vec3<Real> shear{};
    if (f.gap < Real(0)) {
      const ParticleStiffness<Real> k = particle_stiffness(params.particle, kin.radius_i, kin.radius_j);
      particle_normal = k.normal * (-f.gap);
      s.particle_shear_force = cap_magnitude(
          rotate_history(rot, old.particle_shear_force) - f.tangential_velocity * (k.shear * dt),
          sliding_limit(params.particle, particle_normal));
      shear = s.particle_shear_force;
      if constexpr (has_rolling) {
        s.particle_rolling_moment = cap_magnitude(
            rotate_history(rot, old.particle_rolling_moment) - f.rolling_rate * (k.rolling * dt),
            rolling_limit(params.particle, particle_normal, k.contact_radius));
        torque_i += s.particle_rolling_moment;
      }
      if constexpr (has_twisting) {
        s.particle_twisting_moment =
            cap_magnitude(old.particle_twisting_moment - k.twisting * f.twisting_rate * dt,
                          twisting_limit(params.particle, particle_normal, k.contact_radius));
        torque_i += n * s.particle_twisting_moment;
      }
    } else {
      s.particle_shear_force = Vec3<Real>{};
      if constexpr (has_rolling) s.particle_rolling_moment = Vec3<Real>{};
      if constexpr (has_twisting) s.particle_twisting_moment = Real(0);
    }

    // Bond part (Table 2 bottom): incremental springs, checked against the envelope (eqs. 5-9).
    Vec3<Real> bond_force{};
    if constexpr (has_bond) {
      if (old.bond_status == BondStatus::intact) {
        const BondProperties<Real>& b = old.bond;
        // K_tb / K_rb and K_sb / K_nb (Table 2): one division, 0.5 x is exact.
        const Real twist_factor = unchecked::bond_twisting_stiffness(Real(1), params.bond_poisson_ratio);
        const Real shear_factor = Real(0.5) * twist_factor;
        s.bond_normal_force = old.bond_normal_force + b.normal_stiffness * f.approach_rate * dt;
        s.bond_shear_force = rotate_history(rot, old.bond_shear_force) -
                             f.tangential_velocity * (b.normal_stiffness * shear_factor * dt);
        Real rolling2 = Real(0), twisting2 = Real(0);
        if constexpr (has_rolling) {
          s.bond_rolling_moment = rotate_history(rot, old.bond_rolling_moment) -
                                  f.rolling_rate * (b.rolling_stiffness * dt);
          rolling2 = dot(s.bond_rolling_moment, s.bond_rolling_moment);
        }
        if constexpr (has_twisting) {
          s.bond_twisting_moment = old.bond_twisting_moment - b.rolling_stiffness * twist_factor * f.twisting_rate * dt;
          twisting2 = s.bond_twisting_moment * s.bond_twisting_moment;
        }
        const Real shear2 = dot(s.bond_shear_force, s.bond_shear_force);
        const BondResistances<Real> rb = resistances(b);
        if (unchecked::is_broken_squared(s.bond_normal_force, shear2, rolling2, twisting2, rb)) {
          // The bond fails in this step: record how, then drop its part (no debris, no re-forming).
          const EnvelopeResult<Real> e =
              unchecked::envelope_check_squared(s.bond_normal_force, shear2, rolling2, twisting2, rb);
          s.bond_status = BondStatus::broken;
          s.breakage_step = step_index;
          s.failure_side = e.side;
          s.failure_term = e.dominant;
          clear_bond_history(s);
        } else {
          bond_force = n * (-s.bond_normal_force) + s.bond_shear_force;
          shear += s.bond_shear_force;
          if constexpr (has_rolling) torque_i += s.bond_rolling_moment;
          if constexpr (has_twisting) torque_i += n * s.bond_twisting_moment;
        }
      }
    }

    // Totals (eqs. 1-4). Normal force on i is -F_n n; the moments act on i, their opposites on j.
    out.bond_force_i = bond_force;
    out.force_i = n * (-particle_normal) + s.particle_shear_force + bond_force;
    const Vec3<Real> arm = cross(n, shear);
    out.torque_i = arm * f.lever_i + torque_i;
    out.torque_j = arm * f.lever_j - torque_i;
    return out;
  }

 public:

  /// Creates the bond of this contact (at hydrate formation): intact, zero bond forces.
  THMC_HD static State create_bond(const State& old, const BondProperties<Real>& properties,
                                   Real youngs_modulus = Real(0)) noexcept {
    static_assert(has_bond, "thmc::ContactModel::create_bond needs feature::bond");
    State s = old;
    s.bond = properties;
    s.bond_status = BondStatus::intact;
    s.breakage_step = -1;
    s.failure_side = FailureSide{};
    s.failure_term = FailureTerm{};
    clear_bond_history(s);
    if constexpr (has_environment_updates) s.bond_youngs_modulus = youngs_modulus;
    (void)youngs_modulus;
    return s;
  }

  /// Follows a change of temperature, pore pressure or salinity (feature::environment_updates):
  /// stiffnesses scale with the new E_b (the bond geometry is unchanged), resistances become
  /// sigma A_b with the new strengths. The bond's forces carry over; an intact bond whose new
  /// envelope no longer holds them fails at the next step. Pure: returns the updated state.
  THMC_HD static State update_environment(const State& old, const HydrateProperties<Real>& hydrate) noexcept {
    static_assert(has_environment_updates,
                  "thmc::ContactModel::update_environment needs feature::environment_updates");
    State s = old;
    if constexpr (has_environment_updates) {
      if (s.bond_status != BondStatus::none && s.bond_youngs_modulus > Real(0)) {
        const Real scale = hydrate.youngs_modulus / s.bond_youngs_modulus;
        s.bond.normal_stiffness *= scale;
        s.bond.rolling_stiffness *= scale;
      }
      s.bond_youngs_modulus = hydrate.youngs_modulus;
      const BondResistances<Real> r = unchecked::bond_resistances(
          hydrate.tensile_strength, hydrate.compressive_strength, s.bond.bond_radius);  // eqs. 6a,b
      s.bond.tensile_resistance = r.tensile;
      s.bond.compressive_resistance = r.compressive;
    }
    return s;
  }

  /// Total stiffnesses of the contact in its current state (particle part while the spheres
  /// overlap, bond part while intact): the input of the critical time step (contact/timestep.hpp).
  THMC_HD static ContactStiffness<Real> stiffness(const ContactParameters<Real>& params, const State& s,
                                                  Real radius_i, Real radius_j, Real gap) noexcept {
    ContactStiffness<Real> k{};
    if (gap < Real(0)) {
      const ParticleStiffness<Real> p = particle_stiffness(params.particle, radius_i, radius_j);
      k = {p.normal, p.shear, has_rolling ? p.rolling : Real(0), has_twisting ? p.twisting : Real(0)};
    }
    if constexpr (has_bond) {
      if (s.bond_status == BondStatus::intact) {
        const Real nu = params.bond_poisson_ratio;
        k.normal += s.bond.normal_stiffness;
        k.shear += unchecked::bond_shear_stiffness(s.bond.normal_stiffness, nu);
        if constexpr (has_rolling) k.rolling += s.bond.rolling_stiffness;
        if constexpr (has_twisting) k.twisting += unchecked::bond_twisting_stiffness(s.bond.rolling_stiffness, nu);
      }
    }
    (void)s;
    return k;
  }

  /// True while the contact carries an intact bond.
  THMC_HD static bool bonded(const State& s) noexcept {
    if constexpr (has_bond) return s.bond_status == BondStatus::intact;
    (void)s;
    return false;
  }

 private:
  THMC_HD static BondResistances<Real> resistances(const BondProperties<Real>& b) noexcept {
    return {b.tensile_resistance, b.compressive_resistance, b.bond_radius};
  }
  THMC_HD static void clear_bond_history(State& s) noexcept {
    s.bond_normal_force = Real(0);
    s.bond_shear_force = Vec3<Real>{};
    if constexpr (has_rolling) s.bond_rolling_moment = Vec3<Real>{};
    if constexpr (has_twisting) s.bond_twisting_moment = Real(0);
  }
};

}  // namespace thmc
