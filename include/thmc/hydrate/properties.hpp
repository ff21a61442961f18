// thmc: hydrate bond properties from the environment (eqs. 17, 21-24): what a contact law calls when a bond
// forms and whenever temperature, pore pressure or salinity change.
//
// Outside the stability field (L = 0, Zone III) both strengths are 0 (the bond cannot carry load and breaks)
// while the modulus stays at E50(0) = 150.49 MPa, the L -> 0 limit of eq. 17, so stiffness stays finite and
// continuous in the environment.
#pragma once

#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/stability.hpp"
#include "thmc/hydrate/strength.hpp"
#include "thmc/hydrate/weibull.hpp"

namespace thmc {

/// Thermo-hydro-chemical state around a bond. Its bounds (refused) and fitted range (a caveat):
/// thmc/hydrate/domain.hpp, thmc/hydrate/caveats.hpp, docs/physics.md 17.
template <class Real>
struct Environment {
  Real temperature;    ///< T [K]
  Real pore_pressure;  ///< P [Pa]
  Real salinity;       ///< w [wt% NaCl]

  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"temperature", "K", Mirror::keep, "T, in kelvin (domain: thmc::domain)"}, s.temperature...);
    visit(FieldInfo{"pore_pressure", "Pa", Mirror::keep, "P, in pascal (domain: thmc::domain)"}, s.pore_pressure...);
    visit(FieldInfo{"salinity", "wt%", Mirror::keep, "w, NaCl mass fraction in percent, 0 to NaCl saturation"},
          s.salinity...);
  }
};

/// Model choices for the hydrate properties.
template <class Real>
struct HydrateOptions {
  Normalisation normalisation = default_normalisation;    ///< reading of eqs. 21/22
  SizeEffect<Real> size_effect{};                            ///< alpha_s: constant paper_alpha_s by default
  TensileSolver tensile_solver = TensileSolver::closed_form;  ///< how eq. 23 is solved

  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"normalisation", "", Mirror::keep, "reading of eqs. 21/22 (thmc::Normalisation)",
                    int(enum_count<Normalisation>())},
          s.normalisation...);
    visit_nested(visit, "size_effect.", s.size_effect...);
    visit(FieldInfo{"tensile_solver", "", Mirror::keep, "how eq. 23 is solved (thmc::TensileSolver)",
                    int(enum_count<TensileSolver>())},
          s.tensile_solver...);
  }
};

/// Hydrate bond properties.
template <class Real>
struct HydrateProperties {
  Real youngs_modulus;        ///< E_b = E50 [Pa] (eq. 17)
  Real compressive_strength;  ///< sigma_c [Pa] (eq. 23)
  Real tensile_strength;      ///< sigma_t [Pa] (eq. 23)
  Real stability_distance;    ///< L [-] (eqs. 21/22)
  Zone zone;

  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"youngs_modulus", "Pa", Mirror::keep, "E_b = E50 (eq. 17)"}, s.youngs_modulus...);
    visit(FieldInfo{"compressive_strength", "Pa", Mirror::keep, "sigma_c (eq. 23)"}, s.compressive_strength...);
    visit(FieldInfo{"tensile_strength", "Pa", Mirror::keep, "sigma_t (eq. 23)"}, s.tensile_strength...);
    visit(FieldInfo{"stability_distance", "", Mirror::keep, "L (eqs. 21/22), 0 outside the stability field"},
          s.stability_distance...);
    visit(FieldInfo{"zone", "", Mirror::keep, "stability zone (thmc::Zone)", int(enum_count<Zone>())}, s.zone...);
  }
};

namespace unchecked {

/// E_b, sigma_c, sigma_t and L for a bond of volume bond_volume [m^3] (used by a Weibull size effect only).
template <class Real>
THMC_HD inline HydrateProperties<Real> hydrate_properties(const Environment<Real>& env,
                                                          const HydrateOptions<Real>& options,
                                                          Real bond_volume = Real(0)) noexcept {
  const Stability<Real> st =
      unchecked::stability(env.temperature, env.pore_pressure, env.salinity, options.normalisation);
  const Real alpha_s = options.size_effect.alpha_s(bond_volume);
  const Real sigma_t = st.zone == Zone::III
                           ? Real(0)
                           : unchecked::solve_tensile_strength(env.temperature, env.pore_pressure, env.salinity,
                                                               alpha_s, options.normalisation, options.tensile_solver)
                                 .tensile_strength;
  return {unchecked::secant_modulus(st.distance), alpha_s * unchecked::peak_deviator_stress(st.distance), sigma_t,
          st.distance, st.zone};
}

}  // namespace unchecked

/// E_b, sigma_c, sigma_t and L from the environment. Checked: bond_volume > 0 is needed for a Weibull effect.
template <class Real>
HydrateProperties<Real> hydrate_properties(const Environment<Real>& env,
                                           const HydrateOptions<Real>& options = HydrateOptions<Real>{},
                                           Real bond_volume = Real(0)) {
  detail::require_state(env.temperature, env.pore_pressure, env.salinity);
  detail::require_normalisation(options.normalisation);
  detail::require_tensile_solver(options.tensile_solver);
  detail::require_size_effect(options.size_effect);
  if (options.size_effect.kind == SizeEffectKind::weibull)
    detail::require_positive("bond volume", bond_volume, "m^3");
  const HydrateProperties<Real> h = unchecked::hydrate_properties(env, options, bond_volume);
  detail::require_finite_result("hydrate_properties (youngs_modulus)", h.youngs_modulus);
  detail::require_finite_result("hydrate_properties (compressive_strength)", h.compressive_strength);
  detail::require_finite_result("hydrate_properties (tensile_strength)", h.tensile_strength);
  detail::require_finite_result("hydrate_properties (stability_distance)", h.stability_distance);
  return h;
}

}  // namespace thmc
