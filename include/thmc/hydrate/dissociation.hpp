// thmc: hydrate dissociation kinetics outside the stability field (docs/physics.md section 14).
// BEYOND THE PAPER: the paper's bonds have the strength of their stability distance L and none
// outside the field; these functions let a host model hydrate that is still there, dissociating at a
// finite rate, instead. Pure functions, not used by the contact law.
//
// Kim-Bishnoi type kinetics (Kim, Bishnoi, Heidemann & Rizvi 1987): the moles of methane in the
// hydrate fall as dn/dt = -k_d A (f_eq - f), k_d = k_d0 exp(-Delta E / (R T)), A the hydrate surface
// exposed to the pore fluid, f the fugacity of methane and f_eq its value on the equilibrium curve at
// T. Here f = P and f_eq = P_eq(T, w) (ideal gas: the fugacity coefficient of methane, 0.8-0.9 at
// 3-10 MPa and 280 K, is taken as 1), P_eq from the paper's curve (eqs. 15, 18-20); inside the field
// (P >= P_eq) nothing dissociates (formation is not modelled). A bond whose surface recedes uniformly
// (a cylinder dissociating from its side, a sphere, any body with dV/dR = A) loses radius at
//   dR/dt = -k_d (M_H / rho_H) (P_eq - P),
// whatever its size and length: at constant T, P, w its radius falls linearly in time.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/equilibrium.hpp"

namespace thmc {

/// Kinetic and material parameters of dissociation (SI).
template <class Real>
struct DissociationParameters {
  /// Intrinsic rate constant k_d0 [mol / (m^2 Pa s)]: Kim et al. (1987), 1.24e5.
  /// (Clarke & Bishnoi 2001 give 3.6e4 with Delta E = 81 kJ/mol.)
  Real rate_constant = Real(1.24e5);
  /// Activation energy over the gas constant, Delta E / R [K]: Kim et al. (1987), 9400 K (78.2 kJ/mol).
  Real activation_temperature = Real(9400);
  /// Molar volume of the hydrate per mole of methane, M_H / rho_H [m^3/mol]: CH4 . 5.75 H2O,
  /// M_H = 0.11963 kg/mol, rho_H = 910 kg/m^3 (structure I).
  Real molar_volume = Real(0.11963 / 910.0);
};

namespace unchecked {

/// k_d = k_d0 exp(-Delta E / (R T)) [mol / (m^2 Pa s)].
template <class Real>
THMC_HD inline Real dissociation_rate_constant(Real temperature, const DissociationParameters<Real>& p) noexcept {
  return p.rate_constant * std::exp(-p.activation_temperature / temperature);
}

/// Driving force f_eq - f = P_eq(T, w) - P [Pa], 0 inside the stability field.
template <class Real>
THMC_HD inline Real dissociation_driving_force(Real temperature, Real pressure, Real salinity) noexcept {
  const Real d = PaperCurve::pressure(temperature, salinity) - pressure;
  return d > Real(0) ? d : Real(0);
}

/// Molar dissociation flux k_d (f_eq - f) [mol / (m^2 s)] through the hydrate surface, >= 0.
template <class Real>
THMC_HD inline Real dissociation_flux(Real temperature, Real pressure, Real salinity,
                                      const DissociationParameters<Real>& p) noexcept {
  return unchecked::dissociation_rate_constant(temperature, p) *
         unchecked::dissociation_driving_force(temperature, pressure, salinity);
}

/// dR/dt = -k_d (M_H / rho_H) (P_eq - P) [m/s], <= 0: the speed at which the surface recedes.
template <class Real>
THMC_HD inline Real bond_radius_rate(Real temperature, Real pressure, Real salinity,
                                     const DissociationParameters<Real>& p) noexcept {
  return -p.molar_volume * unchecked::dissociation_flux(temperature, pressure, salinity, p);
}

/// Bond radius after time t [s] at a constant environment: max(0, R_0 + (dR/dt) t) [m].
template <class Real>
THMC_HD inline Real dissociated_radius(Real radius, Real time, Real temperature, Real pressure, Real salinity,
                                       const DissociationParameters<Real>& p) noexcept {
  const Real r = radius + unchecked::bond_radius_rate(temperature, pressure, salinity, p) * time;
  return r > Real(0) ? r : Real(0);
}

/// Time for a bond of radius R_0 to dissociate completely at a constant environment [s];
/// +infinity inside the stability field.
template <class Real>
THMC_HD inline Real dissociation_time(Real radius, Real temperature, Real pressure, Real salinity,
                                      const DissociationParameters<Real>& p) noexcept {
  const Real rate = unchecked::bond_radius_rate(temperature, pressure, salinity, p);
  return rate < Real(0) ? radius / -rate : Real(HUGE_VAL);
}

}  // namespace unchecked

namespace detail {
template <class Real>
void require_dissociation_inputs(Real temperature, Real pressure, Real salinity, const DissociationParameters<Real>& p) {
  require_temperature(temperature);
  require_pressure(pressure);
  require_salinity(salinity);
  require_positive("dissociation rate_constant", p.rate_constant, "mol/(m^2 Pa s)");
  require_non_negative("dissociation activation_temperature", p.activation_temperature, "K");
  require_positive("dissociation molar_volume", p.molar_volume, "m^3/mol");
}
}  // namespace detail

/// dR/dt [m/s] (<= 0). Checked.
template <class Real>
Real bond_radius_rate(Real temperature, Real pressure, Real salinity,
                      const DissociationParameters<Real>& p = DissociationParameters<Real>{}) {
  detail::require_dissociation_inputs(temperature, pressure, salinity, p);
  return detail::finite_result("bond_radius_rate", unchecked::bond_radius_rate(temperature, pressure, salinity, p));
}

/// Bond radius after time t at a constant environment [m]. Checked: R_0 >= 0, t >= 0.
template <class Real>
Real dissociated_radius(Real radius, Real time, Real temperature, Real pressure, Real salinity,
                        const DissociationParameters<Real>& p = DissociationParameters<Real>{}) {
  detail::require_non_negative("bond radius", radius, "m");
  detail::require_non_negative("time", time, "s");
  detail::require_dissociation_inputs(temperature, pressure, salinity, p);
  return detail::finite_result("dissociated_radius",
                               unchecked::dissociated_radius(radius, time, temperature, pressure, salinity, p));
}

}  // namespace thmc
