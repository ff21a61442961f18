// thmc: the hydrate bond part of the contact law (paper Table 2 bottom, eqs. 5-9;
// docs/physics.md sections 4 and 5): incremental normal, shear, rolling and twisting springs of
// the cement, checked against the failure envelope every step.
#pragma once

#include <cstdint>
#include <type_traits>

#include "thmc/bond/envelope.hpp"
#include "thmc/bond/properties.hpp"
#include "thmc/bond/stiffness.hpp"
#include "thmc/config.hpp"
#include "thmc/enums.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/hydrate/properties.hpp"
#include "thmc/math/lane.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

enum class BondStatus : Code { none = 0, intact = 1, broken = 2 };

template <>
struct EnumTable<BondStatus> {
  static constexpr const char* name = "BondStatus";
  static constexpr const char* doc = "Bond of a contact: none, intact or broken.";
  static constexpr std::array<EnumName<BondStatus>, 3> values{{{"none", BondStatus::none}, {"intact", BondStatus::intact}, {"broken", BondStatus::broken}}};
};

namespace detail {
// The bond part's optional slices, empty when switched off (empty bases take no space).
template <class L, bool On> struct BondRolling { Vec3<L> bond_rolling_moment; };
template <class L> struct BondRolling<L, false> {};
template <class L, bool On> struct BondTwisting { L bond_twisting_moment; };
template <class L> struct BondTwisting<L, false> {};
template <class L, bool On> struct BondModulus { L bond_youngs_modulus; };  // Pa, current E_b
template <class L> struct BondModulus<L, false> {};

template <class L, class Criterion>
struct BondCore {
  BondProperties<L> bond;
  L bond_normal_force;            ///< F_n,b (N), compression > 0
  Vec3<L> bond_shear_force;       ///< F_s,b on i (N)
  lane::code_t<L, std::int64_t> breakage_step;  ///< step at which the bond broke (-1 once created and intact, 0 if never bonded)
  lane::code_t<L, BondStatus> bond_status;
  lane::code_t<L, typename Criterion::Side> failure_side;  ///< valid when broken
  lane::code_t<L, typename Criterion::Term> failure_term;  ///< valid when broken
};
}  // namespace detail

/// The hydrate bond (Table 2 bottom). Its stiffnesses K_nb, K_rb and resistances come from
/// BondProperties at creation; K_sb = K_nb / (2 (1 + nu_b)) and K_tb = K_rb / (1 + nu_b).
/// When the failure criterion (a policy: eq. 5, EllipticEnvelope, by default) fails, the step
/// records the mode (side, term) and step index, drops the bond's forces in the same step and
/// never re-forms it. With EnvironmentUpdates the state keeps the current E_b so
/// update_environment can rescale the stiffness.
template <class Real, bool Rolling = true, bool Twisting = true, bool EnvironmentUpdates = false,
          class FailureCriterion = EllipticEnvelope>
struct HydrateBond {
  using Criterion = FailureCriterion;  ///< when a bond breaks, and its modes (side x term)
  static_assert(std::is_same_v<std::underlying_type_t<typename Criterion::Side>, Code> &&
                    std::is_same_v<std::underlying_type_t<typename Criterion::Term>, Code>,
                "thmc::HydrateBond: a failure criterion's Side and Term are stored in the state as one byte: declare "
                "them `enum class ... : thmc::Code`");
  using Parameters = BondParameters<Real>;  ///< params.bond of the law
  using Properties = BondProperties<Real>;
  using Environment = HydrateProperties<Real>;
  static constexpr bool is_bond = true;
  static constexpr bool has_rolling = Rolling;
  static constexpr bool has_twisting = Twisting;
  static constexpr bool has_environment_updates = EnvironmentUpdates;

  /// The bond's slice of the state over lane type L (Real: one contact; thmc/math/lane.hpp).
  template <class L>
  struct StateOf : detail::BondCore<L, Criterion>,
                   detail::BondRolling<L, Rolling>,
                   detail::BondTwisting<L, Twisting>,
                   detail::BondModulus<L, EnvironmentUpdates> {
    template <class V, class... S>
    static void visit_fields(V& visit, S&... s) {
      const auto kept = [&](const char* name, const char* unit, const char* meaning, auto&... v) {
        visit(FieldInfo{name, unit, Mirror::keep, meaning}, v...);
      };
      // the bond's constants (FieldInfo::per_bond): a step reads them and never writes them
      const auto of_bond = [&](const char* name, const char* unit, const char* meaning, auto&... v) {
        visit(FieldInfo{name, unit, Mirror::keep, meaning, 0, false, true}, v...);
      };
      of_bond("bond.normal_stiffness", "N/m", "K_nb", s.bond.normal_stiffness...);
      of_bond("bond.rolling_stiffness", "N m/rad", "K_rb", s.bond.rolling_stiffness...);
      of_bond("bond.tensile_resistance", "N", "R_nt = sigma_t A_b", s.bond.tensile_resistance...);
      of_bond("bond.compressive_resistance", "N", "R_nc = sigma_c A_b", s.bond.compressive_resistance...);
      of_bond("bond.bond_radius", "m", "R_b", s.bond.bond_radius...);
      kept("bond_normal_force", "N", "F_n,b, compression > 0", s.bond_normal_force...);
      visit(FieldInfo{"bond_shear_force", "N", Mirror::negate, "F_s,b on i"}, s.bond_shear_force...);
      kept("breakage_step", "", "step at which the bond broke (-1 while intact, 0 if never bonded)",
               s.breakage_step...);
      visit(FieldInfo{"bond_status", "", Mirror::keep, "0 none, 1 intact, 2 broken", int(enum_count<BondStatus>())},
            s.bond_status...);
      visit(FieldInfo{"failure_side", "", Mirror::keep, "side of the failure mode (the criterion's Side; when broken)",
                      int(enum_count<typename Criterion::Side>())},
            s.failure_side...);
      visit(FieldInfo{"failure_term", "", Mirror::keep, "term of the failure mode (the criterion's Term; when broken)",
                      int(enum_count<typename Criterion::Term>())},
            s.failure_term...);
      if constexpr (Rolling)
        visit(FieldInfo{"bond_rolling_moment", "N m", Mirror::negate, "bond rolling moment on i"},
              s.bond_rolling_moment...);
      if constexpr (Twisting)
        kept("bond_twisting_moment", "N m", "bond twisting moment about the normal", s.bond_twisting_moment...);
      if constexpr (EnvironmentUpdates)
        of_bond("bond_youngs_modulus", "Pa", "current E_b (scales the stiffness on updates)", s.bond_youngs_modulus...);
    }
  };
  using State = StateOf<Real>;

  THMC_HD static bool intact(const State& s) noexcept { return s.bond_status == BondStatus::intact; }

  /// One step of the bond over lanes L: the springs of an intact bond, the failure criterion, and
  /// failure in this step (mode recorded lane by lane: a rare event).
  template <class Params, class L, class Sums>
  THMC_HD THMC_INLINE static void step(const Params& params, const StateOf<L>& old, StateOf<L>& s,
                                       const ContactStep<L>& c, Sums& sums) noexcept {
    using R = lane::scalar_t<L>;
    const auto intact = lane::equal<L>(old.bond_status, BondStatus::intact);
    if (lane::none(intact)) return;
    const ContactFrame<L>& f = c.frame;
    const BondProperties<L>& b = old.bond;
    // K_tb / K_rb and K_sb / K_nb (Table 2): one division, 0.5 x is exact.
    const R twist_factor = unchecked::bond_twisting_stiffness(R(1), R(params.bond.poisson_ratio));
    const R shear_factor = R(0.5) * twist_factor;
    // The normal spring advances by the closing of the gap since the last call, from the positions:
    // objective under any host integrator (section 11).
    const L normal_force = old.bond_normal_force + b.normal_stiffness * c.closing;
    const Vec3<L> shear = rotate_history(c.rotation, old.bond_shear_force) -
                          f.tangential_velocity * (b.normal_stiffness * L(shear_factor) * c.dt);
    BondLoads<L> loads{normal_force, dot(shear, shear), L(0), L(0)};
    Vec3<L> rolling = lane::zero3<L>();
    L twisting = L(0);
    if constexpr (Rolling) {
      rolling = rotate_history(c.rotation, old.bond_rolling_moment) - f.rolling_rate * (b.rolling_stiffness * c.dt);
      loads.rolling_squared = dot(rolling, rolling);
    }
    if constexpr (Twisting) {
      twisting = old.bond_twisting_moment - b.rolling_stiffness * L(twist_factor) * f.twisting_rate * c.dt;
      loads.twisting_squared = twisting * twisting;
    }
    const BondResistances<L> rb{b.tensile_resistance, b.compressive_resistance, b.bond_radius};
    const auto broken = Criterion::broken(loads, rb);
    const auto holding = intact && !broken;
    if (lane::all(holding)) {  // the common case: no selects
      s.bond_normal_force = normal_force;
      s.bond_shear_force = shear;
      if constexpr (Rolling) s.bond_rolling_moment = rolling;
      if constexpr (Twisting) s.bond_twisting_moment = twisting;
      sums.bond_force_i = f.normal * (-normal_force) + shear;
      sums.shear_i += shear;
      if constexpr (Rolling) sums.moment_i += rolling;
      if constexpr (Twisting) sums.moment_i += f.normal * twisting;
      return;
    }
    if constexpr (Sums::energy_budget) {  // a breaking spring releases (R F_old) . F_trial / (2 k) (section 16)
      const Vec3<L> zero = lane::zero3<L>();
      L released = detail::slip_dissipation(old.bond_normal_force, normal_force, L(0), b.normal_stiffness) +
                   detail::slip_dissipation(rotate_history(c.rotation, old.bond_shear_force), shear, zero,
                                            b.normal_stiffness * L(shear_factor));
      if constexpr (Rolling)
        released += detail::slip_dissipation(rotate_history(c.rotation, old.bond_rolling_moment), rolling, zero,
                                             b.rolling_stiffness);
      if constexpr (Twisting)
        released += detail::slip_dissipation(old.bond_twisting_moment, twisting, L(0),
                                             b.rolling_stiffness * L(twist_factor));
      sums.energy.breakage += lane::select(intact && broken, released, L(0));
    }
    sums = masked_step(old, s, f.normal, c.step_index, intact, broken, loads, shear, rolling, twisting, sums);
  }

  /// The rest of step() for a block in which some lane does not hold (a bond breaking, or lanes
  /// without an intact bond): holding lanes take the new values; breaking lanes drop the bond's
  /// part (no debris, no re-forming) and record how it failed; the others are unchanged.
  /// (Arguments by value: nothing of the inlined step has to live in memory for this path.)
  template <class L, class M, class Sums>
  THMC_HD static Sums masked_step(const StateOf<L>& old, StateOf<L>& s, const Vec3<L> normal,
                                  const std::int64_t step_index, const M intact, const M broken,
                                  const BondLoads<L> loads, const Vec3<L> shear, const Vec3<L> rolling,
                                  const L twisting, Sums sums) noexcept {
    const L normal_force = loads.normal_force;
    using R = lane::scalar_t<L>;
    const BondResistances<L> rb{old.bond.tensile_resistance, old.bond.compressive_resistance, old.bond.bond_radius};
    const auto holding = intact && !broken;
    const auto breaking = intact && broken;
    const Vec3<L> zero = lane::zero3<L>();
    s.bond_normal_force = lane::select(holding, normal_force, lane::select(breaking, L(0), old.bond_normal_force));
    s.bond_shear_force = lane::select(holding, shear, lane::select(breaking, zero, old.bond_shear_force));
    if constexpr (Rolling)
      s.bond_rolling_moment =
          lane::select(holding, rolling, lane::select(breaking, zero, old.bond_rolling_moment));
    if constexpr (Twisting)
      s.bond_twisting_moment =
          lane::select(holding, twisting, lane::select(breaking, L(0), old.bond_twisting_moment));
    sums.bond_force_i = lane::select(holding, normal * (-normal_force) + shear, sums.bond_force_i);
    sums.shear_i = lane::select(holding, sums.shear_i + shear, sums.shear_i);
    if constexpr (Rolling) sums.moment_i = lane::select(holding, sums.moment_i + rolling, sums.moment_i);
    if constexpr (Twisting)
      sums.moment_i = lane::select(holding, sums.moment_i + normal * twisting, sums.moment_i);
    sums.broke = breaking;
    // The failure in this step: record the mode and the step.
    lane::for_each_lane(breaking, [&](std::size_t l) {
      const BondResistances<R> res{lane::get(rb.tensile, l), lane::get(rb.compressive, l),
                                   lane::get(rb.bond_radius, l)};
      const BondLoads<R> at{lane::get(loads.normal_force, l), lane::get(loads.shear_squared, l),
                            lane::get(loads.rolling_squared, l), lane::get(loads.twisting_squared, l)};
      const auto mode = Criterion::mode(at, res);
      lane::code_at<L>(s.bond_status, l) = BondStatus::broken;
      lane::code_at<L>(s.breakage_step, l) = step_index;
      lane::code_at<L>(s.failure_side, l) = mode.side;
      lane::code_at<L>(s.failure_term, l) = mode.term;
    });
    return sums;
  }

  template <class Params>
  THMC_HD static void add_stiffness(const Params& params, const State& s, ContactStiffness<Real>& k) noexcept {
    if (s.bond_status != BondStatus::intact) return;
    const Real nu = params.bond.poisson_ratio;
    k.normal += s.bond.normal_stiffness;
    k.shear += unchecked::bond_shear_stiffness(s.bond.normal_stiffness, nu);
    if constexpr (Rolling) k.rolling += s.bond.rolling_stiffness;
    if constexpr (Twisting) k.twisting += unchecked::bond_twisting_stiffness(s.bond.rolling_stiffness, nu);
  }

  /// The energy stored in an intact bond's springs (J): 1/2 F^2 / k for each (section 16).
  template <class Params>
  THMC_HD static void add_stored_energy(const Params& params, const State& s, StoredEnergy<Real>& e) noexcept {
    if (s.bond_status != BondStatus::intact) return;
    const Real nu = params.bond.poisson_ratio;
    e.bond_normal += detail::spring_energy(s.bond_normal_force, s.bond.normal_stiffness);
    e.bond_shear += detail::spring_energy(s.bond_shear_force,
                                          unchecked::bond_shear_stiffness(s.bond.normal_stiffness, nu));
    if constexpr (Rolling) e.bond_rolling += detail::spring_energy(s.bond_rolling_moment, s.bond.rolling_stiffness);
    if constexpr (Twisting)
      e.bond_twisting += detail::spring_energy(s.bond_twisting_moment,
                                               unchecked::bond_twisting_stiffness(s.bond.rolling_stiffness, nu));
  }

  /// Creates the bond (at hydrate formation): intact, zero bond forces.
  THMC_HD static void create(State& s, const BondProperties<Real>& properties, Real youngs_modulus) noexcept {
    s.bond = properties;
    s.bond_status = BondStatus::intact;
    s.breakage_step = -1;
    s.failure_side = typename Criterion::Side{};
    s.failure_term = typename Criterion::Term{};
    s.bond_normal_force = Real(0);
    s.bond_shear_force = Vec3<Real>{};
    if constexpr (Rolling) s.bond_rolling_moment = Vec3<Real>{};
    if constexpr (Twisting) s.bond_twisting_moment = Real(0);
    if constexpr (EnvironmentUpdates) s.bond_youngs_modulus = youngs_modulus;
    (void)youngs_modulus;
  }

  /// Follows new hydrate properties over lanes L: stiffnesses scale with E_b (geometry
  /// unchanged), resistances become sigma A_b (eqs. 6a,b). Forces carry over.
  template <class L>
  THMC_HD static void follow_environment(StateOf<L>& s, const HydrateProperties<lane::scalar_t<L>>& hydrate) noexcept {
    if constexpr (EnvironmentUpdates) {
      const L youngs_modulus(hydrate.youngs_modulus);
      const auto rescale = !lane::equal<L>(s.bond_status, BondStatus::none) && s.bond_youngs_modulus > L(0);
      if (lane::any(rescale)) {
        const L scale = youngs_modulus / s.bond_youngs_modulus;
        s.bond.normal_stiffness = lane::select(rescale, s.bond.normal_stiffness * scale, s.bond.normal_stiffness);
        s.bond.rolling_stiffness = lane::select(rescale, s.bond.rolling_stiffness * scale, s.bond.rolling_stiffness);
      }
      s.bond_youngs_modulus = youngs_modulus;
      const BondResistances<L> r = unchecked::bond_resistances(
          L(hydrate.tensile_strength), L(hydrate.compressive_strength), s.bond.bond_radius);  // eqs. 6a,b
      s.bond.tensile_resistance = r.tensile;
      s.bond.compressive_resistance = r.compressive;
    } else {
      (void)s;
      (void)hydrate;
    }
  }
};

}  // namespace thmc
