// thmc: what the parts of a contact law share (docs/physics.md sections 1 and 11).
//
// thmc::ContactLaw<Real, Particle, Bond> (thmc/law.hpp) builds the contact frame and the history
// rotation once per step, lets each part advance its own slice of the state and add its forces,
// and sums them (eqs. 1-4). `Particle` is the grain law (thmc::LinearParticle, Table 2 top;
// thmc::HertzMindlinParticle); `Bond` is the cement (thmc::HydrateBond, Table 2 bottom) or
// thmc::NoBond. Nothing of a part that is left out is computed or stored.
//
// A part provides:
//   using State = ...;        its slice of the per-contact state (a plain aggregate, maybe empty),
//                             with a static visit_fields(S&, V&) describing its fields;
//   static constexpr bool has_rolling, has_twisting;
//   static void step(const Parameters&, const State& old, State& s, const ContactStep<Real>&,
//                    ContactSums<Real>&) noexcept;   // old may alias s: read each field before writing it
//   static void add_stiffness(const Parameters&, const State&, Real radius_i, Real radius_j,
//                             Real gap, ContactStiffness<Real>&) noexcept;
// and a bond part also `static constexpr bool is_bond` and `static bool intact(const State&)`.
// How a field changes when i and j swap is part of its description (FieldInfo::mirror), so
// thmc::mirrored(state) serves every composition.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>

#include "thmc/config.hpp"
#include "thmc/contact/energy.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/math/lane.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Forces and torques of one contact (Real; or of W contacts, one per lane of a SIMD pack). The
/// force on j is -force_i. With the energy budget (Energy), also the step's energy increments.
template <class Real, bool Energy = false>
struct ContactForces {
  Vec3<Real> force_i;       ///< total force on i (N)
  Vec3<Real> bond_force_i;  ///< bond part of force_i (N), for the bond/grain stress split (eq. 25)
  Vec3<Real> torque_i;      ///< total torque on i (N m)
  Vec3<Real> torque_j;      ///< total torque on j (N m)

  template <class V, class... S>
  static void visit_fields(V& visit, S&... f) {
    visit(FieldInfo{"force_i", "N", Mirror::negate, "total force on i"}, f.force_i...);
    visit(FieldInfo{"bond_force_i", "N", Mirror::negate, "bond part of force_i"}, f.bond_force_i...);
    visit(FieldInfo{"torque_i", "N m", Mirror::keep, "total torque on i"}, f.torque_i...);
    visit(FieldInfo{"torque_j", "N m", Mirror::keep, "total torque on j"}, f.torque_j...);
  }
};
/// The forces of a law with the energy budget: the same, and what the step dissipated.
template <class Real>
struct ContactForces<Real, true> : ContactForces<Real, false> {
  EnergyIncrements<Real> energy;  ///< dissipated and released in this step (J; thmc/contact/energy.hpp)

  template <class V, class... S>
  static void visit_fields(V& visit, S&... f) {
    ContactForces<Real, false>::visit_fields(visit, f...);
    EnergyIncrements<Real>::visit_fields(visit, f.energy...);
  }
};

/// What the law computes once per step and hands to every part; L is the lane type
/// (thmc/math/lane.hpp): Real for one contact, a SIMD pack for W.
template <class L>
struct ContactStep {
  const ContactFrame<L>& frame;        ///< current frame and relative motion
  const HistoryRotation<L>& rotation;  ///< carries tangential history from the previous frame
  L radius_i, radius_j;         ///< m
  L dt;                         ///< s since the previous call for this contact
  std::int64_t step_index;      ///< recorded as the breakage step
  L closing;                    ///< gap at the last call - gap now (m): > 0 when closing; 0 at the first call
  L effective_mass;             ///< m* = m_i m_j / (m_i + m_j) (kg); 0 when the law has no damping part
};

/// What a particle part's step reports of its contact to the parts after it (damping): the lanes
/// that touch and the tangent stiffnesses there (N/m).
template <class L>
struct ParticleContact {
  lane::mask_t<L> touching;
  L normal_stiffness, shear_stiffness;
};

/// The masses of a pair (kg), for a law with a damping part; a plane partner has mass_j = +inf.
template <class Real>
struct PairMass {
  Real mass_i, mass_j;
  THMC_HD Real effective() const noexcept { return Real(1) / (Real(1) / mass_i + Real(1) / mass_j); }
};

/// Running sums of the parts' contributions, in the order the parts add them; with Energy, the
/// step's energy increments too (a part adds to them under `if constexpr (Sums::energy_budget)`).
template <class L, bool Energy = false>
struct ContactSums {
  static constexpr bool energy_budget = false;
  Vec3<L> particle_force_i = lane::zero3<L>();  ///< the particle part's force on i (N)
  Vec3<L> bond_force_i = lane::zero3<L>();      ///< the bond part's force on i (N)
  Vec3<L> shear_i = lane::zero3<L>();   ///< shear forces on i acting at the contact point (N): they turn both spheres
  Vec3<L> moment_i = lane::zero3<L>();  ///< rolling and twisting moments on i (N m); j receives their opposites
  lane::mask_t<L> broke = lane::mask_t<L>(false);  ///< the lanes whose bond broke in this step
};
template <class L>
struct ContactSums<L, true> : ContactSums<L, false> {
  static constexpr bool energy_budget = true;
  EnergyIncrements<L> energy{};
};

/// Parameters of a part that has none.
struct NoParameters {};

namespace detail {
template <class T, class> struct same_type { using type = T; };
template <class T, class D> using same_t = typename same_type<T, D>::type;  ///< T, dependent on D
// A part's parameters inside the law's; a part without parameters adds no member (hosts write
// parameters as bytes: nothing to pad).
template <class P> struct BondParameterSlot { P bond{}; };
template <> struct BondParameterSlot<NoParameters> {};
template <class P> struct DampingParameterSlot { P damping{}; };
template <> struct DampingParameterSlot<NoParameters> {};
}  // namespace detail

/// Run-constant parameters of a composed law: one struct per part, each with its own table
/// (`particle`; `bond` with a bond part; `damping` with a damping part). Validated once with validate().
template <class ParticleParams, class BondParams = NoParameters, class DampingParams = NoParameters>
struct ContactParametersOf : detail::BondParameterSlot<BondParams>, detail::DampingParameterSlot<DampingParams> {
  ParticleParams particle{};

  /// The same parameters for the composition without the bond part (a bond-free law takes them).
  template <class B = BondParams, class = std::enable_if_t<!std::is_same_v<B, NoParameters>>>
  THMC_HD operator ContactParametersOf<ParticleParams, detail::same_t<NoParameters, B>, DampingParams>() const noexcept {
    ContactParametersOf<ParticleParams, NoParameters, DampingParams> p;
    p.particle = particle;
    if constexpr (!std::is_same_v<DampingParams, NoParameters>) p.damping = this->damping;
    return p;
  }
};

template <class ParticleParams, class BondParams, class DampingParams>
void validate(const ContactParametersOf<ParticleParams, BondParams, DampingParams>& p) {
  validate(p.particle);
  if constexpr (!std::is_same_v<BondParams, NoParameters>) validate(p.bond);
  if constexpr (!std::is_same_v<DampingParams, NoParameters>) validate(p.damping);
}

namespace detail {
/// The state slice of a part that stores nothing (one type per kind of part: distinct bases).
template <int Kind>
struct EmptySlice {
  template <class V, class... S>
  static void visit_fields(V&, S&...) {}
};

// The part contract (docs/architecture.md), checked by ContactLaw with a message per missing piece.
template <class P, class = void> struct has_parameters : std::false_type {};
template <class P> struct has_parameters<P, std::void_t<typename P::Parameters>> : std::true_type {};
template <class P, class = void> struct has_state_of : std::false_type {};
template <class P>
struct has_state_of<P, std::void_t<typename P::template StateOf<double>, typename P::State>> : std::true_type {};
template <class P, class = void> struct has_feature_flags : std::false_type {};
template <class P>
struct has_feature_flags<P, std::void_t<decltype(bool{P::has_rolling}), decltype(bool{P::has_twisting})>>
    : std::true_type {};
template <class P, class = void> struct is_bond_part : std::false_type {};
template <class P>
struct is_bond_part<P, std::void_t<decltype(bool{P::is_bond}), decltype(bool{P::has_environment_updates}),
                                   typename P::Properties, typename P::Environment>> : std::true_type {};
template <class P, class = void> struct is_damping_part : std::false_type {};
template <class P>
struct is_damping_part<P, std::void_t<decltype(bool{P::is_damping}), typename P::Parameters>> : std::true_type {};

template <class Particle, class Bond, class Damping>
constexpr bool check_parts() {
  static_assert(has_parameters<Particle>::value, "thmc::ContactLaw: the particle part needs `using Parameters`");
  static_assert(has_state_of<Particle>::value,
                "thmc::ContactLaw: the particle part needs `template <class L> using StateOf` and `using State`");
  static_assert(has_feature_flags<Particle>::value,
                "thmc::ContactLaw: the particle part needs `static constexpr bool has_rolling, has_twisting`");
  static_assert(has_state_of<Bond>::value,
                "thmc::ContactLaw: the bond part needs `template <class L> using StateOf` and `using State`");
  static_assert(has_parameters<Bond>::value,
                "thmc::ContactLaw: the bond part needs `using Parameters` (thmc::NoParameters for none)");
  static_assert(is_bond_part<Bond>::value,
                "thmc::ContactLaw: the bond part needs `is_bond`, `has_environment_updates`, `Properties`, "
                "`Environment` (thmc::NoBond for none)");
  static_assert(has_state_of<Damping>::value,
                "thmc::ContactLaw: the damping part needs `template <class L> using StateOf` and `using State`");
  static_assert(is_damping_part<Damping>::value,
                "thmc::ContactLaw: the damping part needs `is_damping` and `Parameters` (thmc::NoDamping for none)");
  return true;
}
}  // namespace detail

/// The damping part of a law without damping: stores and computes nothing.
template <class Real>
struct NoDamping {
  using Parameters = NoParameters;
  template <class L>
  using StateOf = detail::EmptySlice<2>;
  using State = StateOf<Real>;
  static constexpr bool is_damping = false;
  template <class Params, class S, class L, class Sums>
  THMC_HD static void step(const Params&, const S&, S&, const ContactStep<L>&, const ParticleContact<L>&,
                           Sums&) noexcept {}
  template <class Params>
  static Real damping_ratio(const Params&) noexcept { return Real(0); }
};

/// The part for a contact without cement: stores and computes nothing.
template <class Real>
struct NoBond {
  using Parameters = NoParameters;
  template <class L>
  using StateOf = detail::EmptySlice<1>;
  using State = StateOf<Real>;
  struct Properties {};
  struct Environment {};
  static constexpr bool is_bond = false;
  static constexpr bool has_environment_updates = false;
  static constexpr bool has_rolling = false;
  static constexpr bool has_twisting = false;
  template <class Params, class S, class L, class Sums>
  THMC_HD static void step(const Params&, const S&, S&, const ContactStep<L>&, Sums&) noexcept {}
  template <class Params>
  THMC_HD static void add_stored_energy(const Params&, const State&, StoredEnergy<Real>&) noexcept {}
  template <class Params>
  THMC_HD static void add_stiffness(const Params&, const State&, ContactStiffness<Real>&) noexcept {}
  THMC_HD static bool intact(const State&) noexcept { return false; }
};

namespace detail {
/// The stored frame of a contact: the normal and the surface gap at the last step.
template <class L>
struct FrameState {
  Vec3<L> normal;  ///< contact normal at the last step (zero before the first)
  L gap;           ///< surface gap at the last step (m)
};
}  // namespace detail

}  // namespace thmc
