// thmc: the hydrate bond part of the contact law (paper Table 2 bottom, eqs. 5-9;
// docs/physics.md sections 4 and 5): incremental normal, shear, rolling and twisting springs of
// the cement, checked against the failure envelope every step.
#pragma once

#include <cstdint>

#include "thmc/bond/envelope.hpp"
#include "thmc/bond/properties.hpp"
#include "thmc/bond/stiffness.hpp"
#include "thmc/config.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/describe.hpp"
#include "thmc/hydrate/properties.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

enum class BondStatus : std::uint8_t { none = 0, intact = 1, broken = 2 };

namespace detail {
// The bond part's optional slices, empty when switched off (empty bases take no space).
template <class Real, bool On> struct BondRolling { Vec3<Real> bond_rolling_moment; };
template <class Real> struct BondRolling<Real, false> {};
template <class Real, bool On> struct BondTwisting { Real bond_twisting_moment; };
template <class Real> struct BondTwisting<Real, false> {};
template <class Real, bool On> struct BondModulus { Real bond_youngs_modulus; };  // Pa, current E_b
template <class Real> struct BondModulus<Real, false> {};

template <class Real>
struct BondCore {
  BondProperties<Real> bond;
  Real bond_normal_force;            ///< F_n,b (N), compression > 0
  Vec3<Real> bond_shear_force;       ///< F_s,b on i (N)
  std::int64_t breakage_step;        ///< step at which the bond broke (-1 once created and intact, 0 if never bonded)
  BondStatus bond_status;
  FailureSide failure_side;          ///< valid when broken
  FailureTerm failure_term;          ///< valid when broken
};
}  // namespace detail

/// The hydrate bond (Table 2 bottom). Its stiffnesses K_nb, K_rb and resistances come from
/// BondProperties at creation; K_sb = K_nb / (2 (1 + nu_b)) and K_tb = K_rb / (1 + nu_b).
/// After the envelope (eq. 5) fails the step records side, dominant term and step index, drops
/// the bond's forces in the same step and never re-forms it. With EnvironmentUpdates the state
/// keeps the current E_b so update_environment can rescale the stiffness.
template <class Real, bool Rolling = true, bool Twisting = true, bool EnvironmentUpdates = false>
struct HydrateBond {
  using Properties = BondProperties<Real>;
  using Environment = HydrateProperties<Real>;
  static constexpr bool is_bond = true;
  static constexpr bool has_rolling = Rolling;
  static constexpr bool has_twisting = Twisting;
  static constexpr bool has_environment_updates = EnvironmentUpdates;

  struct State : detail::BondCore<Real>,
                 detail::BondRolling<Real, Rolling>,
                 detail::BondTwisting<Real, Twisting>,
                 detail::BondModulus<Real, EnvironmentUpdates> {
    template <class S, class V>
    static void visit_fields(S& s, V& visit) {
      const auto constant = [&](const char* name, const char* unit, const char* meaning, auto& v) {
        visit(FieldInfo{name, unit, Mirror::keep, meaning}, v);
      };
      constant("bond.normal_stiffness", "N/m", "K_nb", s.bond.normal_stiffness);
      constant("bond.rolling_stiffness", "N m/rad", "K_rb", s.bond.rolling_stiffness);
      constant("bond.tensile_resistance", "N", "R_nt = sigma_t A_b", s.bond.tensile_resistance);
      constant("bond.compressive_resistance", "N", "R_nc = sigma_c A_b", s.bond.compressive_resistance);
      constant("bond.bond_radius", "m", "R_b", s.bond.bond_radius);
      constant("bond_normal_force", "N", "F_n,b, compression > 0", s.bond_normal_force);
      visit(FieldInfo{"bond_shear_force", "N", Mirror::negate, "F_s,b on i"}, s.bond_shear_force);
      constant("breakage_step", "", "step at which the bond broke (-1 while intact, 0 if never bonded)", s.breakage_step);
      visit(FieldInfo{"bond_status", "", Mirror::keep, "0 none, 1 intact, 2 broken", 3}, s.bond_status);
      visit(FieldInfo{"failure_side", "", Mirror::keep, "0 tension, 1 compression (valid when broken)", 2},
            s.failure_side);
      visit(FieldInfo{"failure_term", "", Mirror::keep, "0 normal, 1 shear, 2 rolling, 3 twisting (valid when broken)", 4},
            s.failure_term);
      if constexpr (Rolling)
        visit(FieldInfo{"bond_rolling_moment", "N m", Mirror::negate, "bond rolling moment on i"}, s.bond_rolling_moment);
      if constexpr (Twisting)
        constant("bond_twisting_moment", "N m", "bond twisting moment about the normal", s.bond_twisting_moment);
      if constexpr (EnvironmentUpdates)
        constant("bond_youngs_modulus", "Pa", "current E_b (scales the stiffness on updates)", s.bond_youngs_modulus);
    }
  };

  THMC_HD static bool intact(const State& s) noexcept { return s.bond_status == BondStatus::intact; }

  template <class Params>
  THMC_HD static void step(const Params& params, const State& old, State& s, const ContactStep<Real>& c,
                           ContactSums<Real>& sums) noexcept {
    if (old.bond_status != BondStatus::intact) return;
    const ContactFrame<Real>& f = c.frame;
    const Real dt = c.dt;
    const BondProperties<Real>& b = old.bond;
    // K_tb / K_rb and K_sb / K_nb (Table 2): one division, 0.5 x is exact.
    const Real twist_factor = unchecked::bond_twisting_stiffness(Real(1), params.bond_poisson_ratio);
    const Real shear_factor = Real(0.5) * twist_factor;
    // The normal spring advances by the closing of the gap since the last call, from the positions:
    // objective under any host integrator (section 11).
    s.bond_normal_force = old.bond_normal_force + b.normal_stiffness * c.closing;
    s.bond_shear_force = rotate_history(c.rotation, old.bond_shear_force) -
                         f.tangential_velocity * (b.normal_stiffness * shear_factor * dt);
    Real rolling2 = Real(0), twisting2 = Real(0);
    if constexpr (Rolling) {
      s.bond_rolling_moment =
          rotate_history(c.rotation, old.bond_rolling_moment) - f.rolling_rate * (b.rolling_stiffness * dt);
      rolling2 = dot(s.bond_rolling_moment, s.bond_rolling_moment);
    }
    if constexpr (Twisting) {
      s.bond_twisting_moment = old.bond_twisting_moment - b.rolling_stiffness * twist_factor * f.twisting_rate * dt;
      twisting2 = s.bond_twisting_moment * s.bond_twisting_moment;
    }
    const Real shear2 = dot(s.bond_shear_force, s.bond_shear_force);
    const BondResistances<Real> rb{b.tensile_resistance, b.compressive_resistance, b.bond_radius};
    if (unchecked::is_broken_squared(s.bond_normal_force, shear2, rolling2, twisting2, rb)) {
      // The bond fails in this step: record how, then drop its part (no debris, no re-forming).
      const EnvelopeResult<Real> e =
          unchecked::envelope_check_squared(s.bond_normal_force, shear2, rolling2, twisting2, rb);
      s.bond_status = BondStatus::broken;
      s.breakage_step = c.step_index;
      s.failure_side = e.side;
      s.failure_term = e.dominant;
      clear_history(s);
      return;
    }
    sums.bond_force_i = f.normal * (-s.bond_normal_force) + s.bond_shear_force;
    sums.shear_i += s.bond_shear_force;
    if constexpr (Rolling) sums.moment_i += s.bond_rolling_moment;
    if constexpr (Twisting) sums.moment_i += f.normal * s.bond_twisting_moment;
  }

  template <class Params>
  THMC_HD static void add_stiffness(const Params& params, const State& s, ContactStiffness<Real>& k) noexcept {
    if (s.bond_status != BondStatus::intact) return;
    const Real nu = params.bond_poisson_ratio;
    k.normal += s.bond.normal_stiffness;
    k.shear += unchecked::bond_shear_stiffness(s.bond.normal_stiffness, nu);
    if constexpr (Rolling) k.rolling += s.bond.rolling_stiffness;
    if constexpr (Twisting) k.twisting += unchecked::bond_twisting_stiffness(s.bond.rolling_stiffness, nu);
  }

  /// Creates the bond (at hydrate formation): intact, zero bond forces.
  THMC_HD static void create(State& s, const BondProperties<Real>& properties, Real youngs_modulus) noexcept {
    s.bond = properties;
    s.bond_status = BondStatus::intact;
    s.breakage_step = -1;
    s.failure_side = FailureSide{};
    s.failure_term = FailureTerm{};
    clear_history(s);
    if constexpr (EnvironmentUpdates) s.bond_youngs_modulus = youngs_modulus;
    (void)youngs_modulus;
  }

  /// Follows new hydrate properties: stiffnesses scale with E_b (geometry unchanged), resistances
  /// become sigma A_b (eqs. 6a,b). Forces carry over.
  THMC_HD static void follow_environment(State& s, const HydrateProperties<Real>& hydrate) noexcept {
    if constexpr (EnvironmentUpdates) {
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
  }

 private:
  THMC_HD static void clear_history(State& s) noexcept {
    s.bond_normal_force = Real(0);
    s.bond_shear_force = Vec3<Real>{};
    if constexpr (Rolling) s.bond_rolling_moment = Vec3<Real>{};
    if constexpr (Twisting) s.bond_twisting_moment = Real(0);
  }
};

}  // namespace thmc
