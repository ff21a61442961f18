// thmc: the model's domain (docs/physics.md section 17). Hard bounds of the environment: outside them
// no hydrate-bearing sediment exists, and the value is most likely in other units, so the checked
// entry points refuse it with a message naming the likely mistake (a temperature in degrees C, a
// pressure in MPa). Inside them every value is a possible condition (outside the stability field
// a bond has no strength: L = 0).
#pragma once

#include <string>

#include "thmc/error.hpp"

namespace thmc {
namespace domain {
/// Temperature T (K): below 100 K, far colder than any hydrate equilibrium datum (the coldest the
/// tests compare with are at 190 K) and than any sediment; above, beyond the critical point of
/// water (no liquid pore water).
inline constexpr double min_temperature = 100.0;
inline constexpr double max_temperature = 647.096;
/// Pore pressure P (Pa): below 1 kPa, below methane hydrate's equilibrium even at the coldest
/// data (2.2 MPa at 273 K); above 1 GPa, beyond sediments and the model (methane hydrate sI changes
/// structure).
inline constexpr double min_pressure = 1.0e3;
inline constexpr double max_pressure = 1.0e9;


/// Why a temperature T (K) is outside the model's domain, naming the likely unit mistake; empty
/// inside it (and for NaN, which the checks refuse as not finite).
inline std::string temperature_problem(double temperature) {
  if (temperature < min_temperature)
    return "must be >= " + detail::shortest_decimal(min_temperature) +
           " K: far colder than any condition of the model; a temperature in degrees C or F? 5 C = 41 F = 278.15 K";
  if (temperature > max_temperature)
    return "must be <= " + detail::shortest_decimal(max_temperature) +
           " K, the critical point of water: no pore water above it";
  return {};
}
/// Why a pore pressure P (Pa) is outside the model's domain, naming the likely unit mistake; empty
/// inside it.
inline std::string pressure_problem(double pressure) {
  if (pressure < min_pressure)
    return "must be >= " + detail::shortest_decimal(min_pressure) +
           " Pa: below any hydrate's stability (2.2 MPa at 273 K); a pressure in MPa or bar? 10 MPa = 100 bar = 1e7 Pa";
  if (pressure > max_pressure)
    return "must be <= " + detail::shortest_decimal(max_pressure) +
           " Pa (1 GPa): beyond any sediment and the model; a pressure in Pa read as kPa or hPa?";
  return {};
}
}  // namespace domain

namespace detail {
/// T within the hard bounds, or refused naming the likely unit.
template <class Real>
void require_temperature(Real temperature) {
  require_finite("temperature T", temperature, "K");
  const std::string why = domain::temperature_problem(double(temperature));
  if (!why.empty()) throw_invalid("temperature T", temperature, "K", why);
}
/// P within the hard bounds, or refused naming the likely unit.
template <class Real>
void require_pressure(Real pressure) {
  require_finite("pressure P", pressure, "Pa");
  const std::string why = domain::pressure_problem(double(pressure));
  if (!why.empty()) throw_invalid("pressure P", pressure, "Pa", why);
}
}  // namespace detail

}  // namespace thmc
