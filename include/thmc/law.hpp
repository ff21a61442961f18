// thmc: the contact law, composed at compile time from a particle part and a bond part
// (docs/physics.md sections 1, 2, 4, 5, 11).
//
//   using Model = thmc::ContactModel<double, thmc::feature::full>;   // Table 2: linear grains + hydrate bond
//   // or any composition: thmc::ContactLaw<double, thmc::HertzMindlinParticle<double, true, true>,
//   //                                       thmc::HydrateBond<double, true, true, false>>
//   Model::State s{};                                  // a new, unbonded contact
//   s = Model::create_bond(s, bond_properties, E_b);   // at hydrate formation
//   auto r = Model::step(params, s, kinematics, dt, step_index);   // every step: pure
//   s = r.state;  apply r.forces
//   // or, in place on a host's state array (same result): forces = Model::update(params, s, ...)
//
// The per-contact State is a trivially copyable aggregate of plain numbers: a host keeps it in a
// flat array and writes it to restart files as bytes. Switched-off parts are absent from it.
#pragma once

#include <cstdint>
#include <type_traits>

#include "thmc/bond/part.hpp"
#include "thmc/config.hpp"
#include "thmc/contact/hertz_mindlin.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

template <class Real, class Particle, class Bond = NoBond<Real>>
struct ContactLaw {
  static_assert(std::is_floating_point_v<Real>, "thmc::ContactModel: Real must be a floating-point type");

  using particle_part = Particle;
  using bond_part = Bond;
  using Parameters = ContactParametersOf<Real, typename Particle::Parameters>;

  static constexpr bool has_rolling = Particle::has_rolling;
  static constexpr bool has_twisting = Particle::has_twisting;
  static constexpr bool has_bond = Bond::is_bond;
  static constexpr bool has_environment_updates = has_bond && Bond::has_environment_updates;

  /// Per-contact state: the parts' slices and the last normal. Value-initialise (`State s{}`)
  /// for a new, unbonded contact. Trivially copyable: a host keeps it in a flat array and
  /// writes it to restart files as bytes.
  struct State : detail::FrameState<Real>, Particle::State, Bond::State {
    /// Every field: the normal, then the particle part's, then the bond part's.
    template <class S, class V>
    static void visit_fields(S& s, V& visit) {
      visit(FieldInfo{"normal", "", Mirror::negate, "contact normal from i to j at the last step"}, s.normal);
      visit(FieldInfo{"gap", "m", Mirror::keep, "surface gap at the last step"}, s.gap);
      Particle::State::visit_fields(static_cast<detail::same_const_t<S, typename Particle::State>&>(s), visit);
      Bond::State::visit_fields(static_cast<detail::same_const_t<S, typename Bond::State>&>(s), visit);
    }
  };
  static_assert(std::is_trivially_copyable_v<State>, "thmc::ContactModel: State must stay a plain value");

  struct StepResult {
    ContactForces<Real> forces;
    State state;
  };

  /// One explicit step: old state in, forces and new state out. Pure and noexcept.
  /// The incremental springs advance by the kinematics' velocities over dt, so dt is the time since
  /// the previous call for this contact (leapfrog: x_n with v_{n-1/2}); pass dt = 0 for an initial
  /// force evaluation. step_index is recorded as the breakage step if the bond fails in this step.
  THMC_HD static StepResult step(const Parameters& params, const State& old, const PairKinematics<Real>& kin,
                                 Real dt, std::int64_t step_index) noexcept {
    StepResult r;
    r.state = old;
    r.forces = advance(params, old, contact_frame(kin, old.normal), kin.radius_i, kin.radius_j, dt, step_index, r.state);
    return r;
  }

  /// The same step from a frame the host built itself (e.g. thmc::plane_contact_frame for a
  /// sphere on a wall); radius_j is the partner's radius (plane_radius() for a plane).
  THMC_HD static StepResult step(const Parameters& params, const State& old, const ContactFrame<Real>& frame,
                                 Real radius_i, Real radius_j, Real dt, std::int64_t step_index) noexcept {
    StepResult r;
    r.state = old;
    r.forces = advance(params, old, frame, radius_i, radius_j, dt, step_index, r.state);
    return r;
  }

  /// The same step with the state updated in place (what a host with a flat state array calls):
  /// identical results to step(), without copying the unchanged parts of the state.
  THMC_HD static ContactForces<Real> update(const Parameters& params, State& state, const PairKinematics<Real>& kin,
                                            Real dt, std::int64_t step_index) noexcept {
    return advance(params, state, contact_frame(kin, state.normal), kin.radius_i, kin.radius_j, dt, step_index, state);
  }

  /// Total stiffnesses of the contact in its current state (particle part while the spheres
  /// overlap, bond part while intact): the input of the critical time step (contact/timestep.hpp).
  THMC_HD static ContactStiffness<Real> stiffness(const Parameters& params, const State& s, Real radius_i,
                                                  Real radius_j, Real gap) noexcept {
    ContactStiffness<Real> k{};
    Particle::add_stiffness(params, s, radius_i, radius_j, gap, k);
    Bond::add_stiffness(params, s, k);
    return k;
  }

  /// Creates the bond of this contact (at hydrate formation): intact, zero bond forces, at rest
  /// at the gap of the contact's next step. (The stored frame is cleared, so a gap recorded
  /// steps ago, by a host that skips pairs that are apart, is never read as a motion of the new
  /// bond; the next step takes its normal as the previous one.)
  /// youngs_modulus (E_b, Pa) is kept only with environment updates.
  THMC_HD static State create_bond(const State& old, const typename Bond::Properties& properties,
                                   Real youngs_modulus = Real(0)) noexcept {
    static_assert(has_bond, "thmc::ContactModel::create_bond needs feature::bond");
    State s = old;
    if constexpr (has_bond) Bond::create(s, properties, youngs_modulus);
    s.normal = Vec3<Real>{};
    s.gap = Real(0);
    return s;
  }

  /// Follows a change of temperature, pore pressure or salinity (environment updates):
  /// stiffnesses scale with the new E_b (the bond geometry is unchanged), resistances become
  /// sigma A_b with the new strengths. The bond's forces carry over; an intact bond whose new
  /// envelope no longer holds them fails at the next step. Pure: returns the updated state.
  THMC_HD static State update_environment(const State& old, const typename Bond::Environment& hydrate) noexcept {
    static_assert(has_environment_updates,
                  "thmc::ContactModel::update_environment needs feature::environment_updates");
    State s = old;
    if constexpr (has_environment_updates) Bond::follow_environment(s, hydrate);
    return s;
  }

  /// True while the contact carries an intact bond.
  THMC_HD static bool bonded(const State& s) noexcept { return Bond::intact(s); }

  /// The radius to pass for a plane partner: large enough that every radius combination of the
  /// parts equals its plane limit to rounding (2 r_i for Table 2's R, r_i for Hertz's R*).
  THMC_HD static constexpr Real plane_radius(Real radius_i) noexcept { return radius_i * Real(0x1p60); }

 protected:
  // The step itself. `s` starts as a copy of `old` or is `old` itself: every field of old is read
  // before the same field of s is written.
  THMC_HD static ContactForces<Real> advance(const Parameters& params, const State& old, const ContactFrame<Real>& f,
                                             Real radius_i, Real radius_j, Real dt, std::int64_t step_index,
                                             State& s) noexcept {
    const Vec3<Real>& n = f.normal;
    const bool first = dot(old.normal, old.normal) == Real(0);
    const Vec3<Real> old_normal = first ? n : old.normal;
    const Real closing = first ? Real(0) : old.gap - f.gap;
    s.normal = n;
    s.gap = f.gap;
    const HistoryRotation<Real> rotation = history_rotation(old_normal, f, dt);
    const ContactFrame<Real> rates = mid_step_rates(f, rotation, closing);
    const ContactStep<Real> c{rates, rotation, radius_i, radius_j, dt, step_index, closing};
    ContactSums<Real> sums;
    Particle::step(params, old, s, c, sums);
    Bond::step(params, old, s, c, sums);
    // Totals (eqs. 1-4): the shear forces act at the contact point; the moments act on i, their
    // opposites on j.
    ContactForces<Real> out;
    out.bond_force_i = sums.bond_force_i;
    out.force_i = sums.particle_force_i + sums.bond_force_i;
    const Vec3<Real> arm = cross(n, sums.shear_i);
    out.torque_i = arm * f.lever_i + sums.moment_i;
    out.torque_j = arm * f.lever_j - sums.moment_i;
    return out;
  }
};

/// Short spellings of the common compositions (bit flags, combine with |).
namespace feature {
inline constexpr unsigned rolling = 1u;              ///< rolling resistance (particle and bond parts)
inline constexpr unsigned twisting = 2u;             ///< twisting resistance (particle and bond parts)
inline constexpr unsigned bond = 4u;                 ///< the hydrate bond part
inline constexpr unsigned environment_updates = 8u;  ///< bond properties may follow a changing T, P, w
inline constexpr unsigned particle_only = rolling | twisting;
inline constexpr unsigned full = rolling | twisting | bond;
inline constexpr unsigned all = full | environment_updates;
}  // namespace feature

namespace detail {
template <class Real, unsigned Features, bool Bonded = (Features & feature::bond) != 0>
struct bond_part_for {
  using type = HydrateBond<Real, (Features & feature::rolling) != 0, (Features & feature::twisting) != 0,
                           (Features & feature::environment_updates) != 0>;
};
template <class Real, unsigned Features>
struct bond_part_for<Real, Features, false> {
  using type = NoBond<Real>;
};
template <class Real, unsigned Features, class Particle>
using law_for = ContactLaw<Real, Particle, typename bond_part_for<Real, Features>::type>;
}  // namespace detail

/// Run-constant parameters of the Table 2 law (linear grains), validated once with validate().
template <class Real>
using ContactParameters = ContactParametersOf<Real, ParticleParameters<Real>>;

/// The paper's law (Table 2): linear grains (LinearParticle) and, with feature::bond, the hydrate
/// bond (HydrateBond). `ParticleTemplate` puts the bond on another grain law, e.g.
/// thmc::ContactModel<double, thmc::feature::full, thmc::HertzMindlinParticle>.
template <class Real, unsigned Features = feature::full,
          template <class, bool, bool> class ParticleTemplate = LinearParticle>
struct ContactModel
    : detail::law_for<Real, Features,
                      ParticleTemplate<Real, (Features & feature::rolling) != 0, (Features & feature::twisting) != 0>> {
  static_assert((Features & ~feature::all) == 0, "thmc::ContactModel: unknown feature bit");
  static_assert(!(Features & feature::environment_updates) || (Features & feature::bond),
                "thmc::ContactModel: feature::environment_updates needs feature::bond");
};

/// The per-contact state of ContactModel<Real, Features>.
template <class Real, unsigned Features>
using ContactState = typename ContactModel<Real, Features>::State;

}  // namespace thmc
