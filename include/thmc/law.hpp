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
#include "thmc/contact/damping.hpp"
#include "thmc/contact/hertz_mindlin.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

namespace detail {
/// The state of a law composed of these parts over lane type L: the frame, then the parts' slices.
template <class L, class Particle, class Bond, class Damping>
struct LawState : FrameState<L>,
                  Particle::template StateOf<L>,
                  Bond::template StateOf<L>,
                  Damping::template StateOf<L> {
  /// Every field: the normal, then the particle part's, the bond part's, the damping part's.
  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"normal", "", Mirror::negate, "contact normal from i to j at the last step", 0, true}, s.normal...);
    visit(FieldInfo{"gap", "m", Mirror::keep, "surface gap at the last step"}, s.gap...);
    Particle::template StateOf<L>::visit_fields(visit, s...);
    Bond::template StateOf<L>::visit_fields(visit, s...);
    Damping::template StateOf<L>::visit_fields(visit, s...);
  }
};
}  // namespace detail

template <class Real, class Particle, class Bond = NoBond<Real>, class Damping = NoDamping<Real>,
          class Timing = HalfStepVelocities, bool EnergyBudget = false>
struct ContactLaw {
  static_assert(std::is_floating_point_v<Real>, "thmc::ContactModel: Real must be a floating-point type");
  static_assert(detail::check_parts<Particle, Bond, Damping>());

  using real_type = Real;
  using particle_part = Particle;
  using bond_part = Bond;
  using damping_part = Damping;
  using velocity_timing = Timing;  ///< when the host's velocities are taken (thmc/contact/kinematics.hpp)
  using Parameters =
      ContactParametersOf<typename Particle::Parameters, typename Bond::Parameters, typename Damping::Parameters>;

  static constexpr bool has_rolling = Particle::has_rolling;
  static constexpr bool has_twisting = Particle::has_twisting;
  static constexpr bool has_bond = Bond::is_bond;
  static constexpr bool has_environment_updates = has_bond && Bond::has_environment_updates;
  static constexpr bool has_damping = Damping::is_damping;
  static constexpr bool half_step_velocities = Timing::half_step;
  /// The step returns what it dissipated (Forces::energy; thmc/contact/energy.hpp).
  static constexpr bool has_energy_budget = EnergyBudget;

  /// The state over lane type L (thmc/math/lane.hpp): the frame, then the parts' slices.
  /// StateOf<Real> is the per-contact State; StateOf<pack> the SoA block of thmc/batch.hpp. It
  /// depends on the parts alone: laws that differ only in velocity timing or energy budget share
  /// it, so a host may switch those between runs on the same stored states.
  template <class L>
  using StateOf = detail::LawState<L, Particle, Bond, Damping>;
  /// Per-contact state: the parts' slices and the last normal. Value-initialise (`State s{}`)
  /// for a new, unbonded contact. Trivially copyable: a host keeps it in a flat array and
  /// writes it to restart files as bytes.
  using State = StateOf<Real>;
  static_assert(std::is_trivially_copyable_v<State>, "thmc::ContactModel: State must stay a plain value");

  /// What a step returns besides the state, over lanes L: forces and torques, and with the energy
  /// budget the step's energy increments (`forces.energy`).
  template <class L>
  using ForcesOf = ContactForces<L, EnergyBudget>;
  using Forces = ForcesOf<Real>;

  struct StepResult {
    Forces forces;
    State state;
  };

  /// One explicit step: old state in, forces and new state out. Pure and noexcept.
  /// The incremental springs advance by the kinematics' velocities over dt, so dt is the time since
  /// the previous call for this contact (leapfrog: x_n with v_{n-1/2}); pass dt = 0 for an initial
  /// force evaluation. step_index is recorded as the breakage step if the bond fails in this step.
  THMC_HD THMC_INLINE static StepResult step(const Parameters& params, const State& old,
                                             const PairKinematics<Real>& kin, Real dt, std::int64_t step_index) noexcept {
    static_assert(!has_damping, "thmc::ContactLaw: a law with damping needs the masses: step(params, state, "
                                "kinematics, PairMass{m_i, m_j}, dt, step_index)");
    return step(params, old, kin, PairMass<Real>{}, dt, step_index);
  }
  /// The same with the pair's masses (kg), which the damping part needs (ignored without it).
  THMC_HD THMC_INLINE static StepResult step(const Parameters& params, const State& old,
                                             const PairKinematics<Real>& kin, const PairMass<Real>& mass, Real dt,
                                             std::int64_t step_index) noexcept {
    StepResult r;
    r.state = old;
    advance<Real>(params, old, contact_frame(kin, old.normal), kin.radius_i, kin.radius_j, dt, step_index, r.state,
                  r.forces, effective_mass(mass));
    return r;
  }

  /// The same step from a frame the host built itself (e.g. thmc::plane_contact_frame for a
  /// sphere on a wall); radius_j is the partner's radius (plane_radius() for a plane).
  THMC_HD THMC_INLINE static StepResult step(const Parameters& params, const State& old,
                                             const ContactFrame<Real>& frame, Real radius_i, Real radius_j, Real dt,
                                             std::int64_t step_index) noexcept {
    static_assert(!has_damping, "thmc::ContactLaw: a law with damping needs the masses (mass_j = +inf for a plane)");
    return step(params, old, frame, radius_i, radius_j, PairMass<Real>{}, dt, step_index);
  }
  THMC_HD THMC_INLINE static StepResult step(const Parameters& params, const State& old,
                                             const ContactFrame<Real>& frame, Real radius_i, Real radius_j,
                                             const PairMass<Real>& mass, Real dt, std::int64_t step_index) noexcept {
    StepResult r;
    r.state = old;
    advance<Real>(params, old, frame, radius_i, radius_j, dt, step_index, r.state, r.forces, effective_mass(mass));
    return r;
  }

  /// The same step with the state updated in place (what a host with a flat state array calls):
  /// identical results to step(), without copying the unchanged parts of the state.
  THMC_HD THMC_INLINE static Forces update(const Parameters& params, State& state, const PairKinematics<Real>& kin,
                                           Real dt, std::int64_t step_index) noexcept {
    static_assert(!has_damping, "thmc::ContactLaw: a law with damping needs the masses: update(params, state, "
                                "kinematics, PairMass{m_i, m_j}, dt, step_index)");
    return update(params, state, kin, PairMass<Real>{}, dt, step_index);
  }
  THMC_HD THMC_INLINE static Forces update(const Parameters& params, State& state, const PairKinematics<Real>& kin,
                                           const PairMass<Real>& mass, Real dt, std::int64_t step_index) noexcept {
    Forces out;
    advance<Real>(params, state, contact_frame(kin, state.normal), kin.radius_i, kin.radius_j, dt, step_index, state,
                  out, effective_mass(mass));
    return out;
  }

  /// m* of the pair for the damping part (0 without one: nothing reads it).
  THMC_HD static Real effective_mass(const PairMass<Real>& mass) noexcept {
    if constexpr (has_damping) return mass.effective();
    (void)mass;
    return Real(0);
  }
  /// The damping ratio of the pair's modes (0 without damping): the argument of
  /// pair_critical_time_step(k, body_i, body_j, ratio) (contact/timestep.hpp).
  static Real damping_ratio(const Parameters& params) noexcept { return Damping::damping_ratio(params); }

  /// Total stiffnesses of the contact in its current state (particle part while the spheres
  /// overlap, bond part while intact): the input of the critical time step (contact/timestep.hpp).
  THMC_HD static ContactStiffness<Real> stiffness(const Parameters& params, const State& s, Real radius_i,
                                                  Real radius_j, Real gap) noexcept {
    ContactStiffness<Real> k{};
    Particle::add_stiffness(params, s, radius_i, radius_j, gap, k);
    Bond::add_stiffness(params, s, k);
    return k;
  }

  /// The elastic energy stored in the contact's springs (J; thmc/contact/energy.hpp), from the
  /// state after a step: the particle part's at the state's gap, the bond's while intact.
  THMC_HD static StoredEnergy<Real> stored_energy(const Parameters& params, const State& s, Real radius_i,
                                                  Real radius_j) noexcept {
    StoredEnergy<Real> e;
    Particle::add_stored_energy(params, s, radius_i, radius_j, s.gap, e);
    Bond::add_stored_energy(params, s, e);
    return e;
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
    if constexpr (has_environment_updates) Bond::template follow_environment<Real>(s, hydrate);
    return s;
  }

  /// True while the contact carries an intact bond.
  THMC_HD static bool bonded(const State& s) noexcept { return Bond::intact(s); }

  /// The radius to pass for a plane partner: large enough that every radius combination of the
  /// parts equals its plane limit to rounding (2 r_i for Table 2's R, r_i for Hertz's R*).
  THMC_HD static constexpr Real plane_radius(Real radius_i) noexcept { return radius_i * Real(0x1p60); }

  /// The step itself over lanes L (Real: one contact; a SIMD pack: W contacts, thmc/batch.hpp),
  /// from the current frame: the new state in `s`, the forces in `out`. `s` starts as a copy of
  /// `old` or is `old` itself: every field of old is read before the same field of s is written.
  /// `broke`, when given, receives the lanes whose bond broke in this step.
  template <class L>
  THMC_HD THMC_INLINE static void advance(const Parameters& params, const StateOf<L>& old, const ContactFrame<L>& f,
                                          const L& radius_i, const L& radius_j, const L& dt, std::int64_t step_index,
                                          StateOf<L>& s, ForcesOf<L>& out, const L& effective_mass = L(0),
                                          lane::mask_t<L>* broke = nullptr) noexcept {
    const Vec3<L>& n = f.normal;
    const auto first = dot(old.normal, old.normal) == L(0);
    const Vec3<L> old_normal = lane::select(first, n, old.normal);
    const L closing = lane::select(first, L(0), old.gap - f.gap);
    s.normal = n;
    s.gap = f.gap;
    const HistoryRotation<L> rotation = history_rotation<L, Timing::half_step>(old_normal, f, dt);
    const ContactFrame<L> rates = mid_step_rates<Timing::half_step>(f, rotation, closing);
    const ContactStep<L> c{rates, rotation, radius_i, radius_j, dt, step_index, closing, effective_mass};
    ContactSums<L, EnergyBudget> sums;
    const ParticleContact<L> contact = Particle::step(params, old, s, c, sums);
    Damping::step(params, old, s, c, contact, sums);
    Bond::step(params, old, s, c, sums);
    if (broke) *broke = sums.broke;
    // A pair apart with no intact bond keeps nothing: its sliders are reset, and its frame is
    // cleared, so its next step is a first step whether the host steps it meanwhile or skips it.
    auto idle = !(f.gap < L(0));
    if constexpr (has_bond) idle = idle && !lane::equal<L>(s.bond_status, BondStatus::intact);
    // (Without a branch: under `if (lane::any(idle))` g++ 12.2 at -O2 and -O3 leaves a one-lane
    // pack's breaking bond with its old rolling z and twisting moments, PairBatcher.EightLanesAndOneLane;
    // not with -fno-ipa-modref, -fno-tree-pre or -fno-strict-aliasing.)
    s.normal = lane::select(idle, lane::zero3<L>(), s.normal);
    s.gap = lane::select(idle, L(0), s.gap);
    // Totals (eqs. 1-4): the shear forces act at the contact point; the moments act on i, their
    // opposites on j.
    out.bond_force_i = sums.bond_force_i;
    out.force_i = sums.particle_force_i + sums.bond_force_i;
    const Vec3<L> arm = cross(n, sums.shear_i);
    out.torque_i = arm * f.lever_i + sums.moment_i;
    out.torque_j = arm * f.lever_j - sums.moment_i;
    if constexpr (EnergyBudget) out.energy = sums.energy;
  }

  /// Follows a change of T, P or w over lanes L (see update_environment): the block form.
  template <class L>
  THMC_HD static void follow_environment(StateOf<L>& s, const typename Bond::Environment& hydrate) noexcept {
    static_assert(has_environment_updates,
                  "thmc::ContactModel::follow_environment needs feature::environment_updates");
    if constexpr (has_environment_updates) Bond::template follow_environment<L>(s, hydrate);
  }
};

/// Short spellings of the common compositions (bit flags, combine with |).
namespace feature {
inline constexpr unsigned rolling = 1u;              ///< rolling resistance (particle and bond parts)
inline constexpr unsigned twisting = 2u;             ///< twisting resistance (particle and bond parts)
inline constexpr unsigned bond = 4u;                 ///< the hydrate bond part
inline constexpr unsigned environment_updates = 8u;  ///< bond properties may follow a changing T, P, w
inline constexpr unsigned damping = 16u;             ///< viscous dashpots (contact/damping.hpp); off in `all`
/// the host passes on-step velocities v_n (OnStepVelocities); without it, v_(n-1/2) (the default)
inline constexpr unsigned on_step_velocities = 32u;
/// the step returns the energy it dissipates (thmc/contact/energy.hpp); off in `all`
inline constexpr unsigned energy_budget = 64u;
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
using law_for = ContactLaw<Real, Particle, typename bond_part_for<Real, Features>::type,
                           std::conditional_t<(Features & feature::damping) != 0, ViscousDamping<Real>, NoDamping<Real>>,
                           std::conditional_t<(Features & feature::on_step_velocities) != 0, OnStepVelocities,
                                              HalfStepVelocities>,
                           (Features & feature::energy_budget) != 0>;
}  // namespace detail

/// Run-constant parameters of the Table 2 law (linear grains and the hydrate bond), validated once
/// with validate(): `particle` (ParticleParameters) and `bond` (BondParameters).
template <class Real>
using ContactParameters = ContactParametersOf<ParticleParameters<Real>, BondParameters<Real>>;

/// The paper's law (Table 2): linear grains (LinearParticle) and, with feature::bond, the hydrate
/// bond (HydrateBond). `ParticleTemplate` puts the bond on another grain law, e.g.
/// thmc::ContactModel<double, thmc::feature::full, thmc::HertzMindlinParticle>.
template <class Real, unsigned Features = feature::full,
          template <class, bool, bool> class ParticleTemplate = LinearParticle>
struct ContactModel
    : detail::law_for<Real, Features,
                      ParticleTemplate<Real, (Features & feature::rolling) != 0, (Features & feature::twisting) != 0>> {
  static_assert((Features & ~(feature::all | feature::damping | feature::on_step_velocities |
                              feature::energy_budget)) == 0,
                "thmc::ContactModel: unknown feature bit");
  static_assert(!(Features & feature::environment_updates) || (Features & feature::bond),
                "thmc::ContactModel: feature::environment_updates needs feature::bond");
};

/// The per-contact state of ContactModel<Real, Features>.
template <class Real, unsigned Features>
using ContactState = typename ContactModel<Real, Features>::State;

}  // namespace thmc
