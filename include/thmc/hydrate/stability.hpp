// thmc: hydrate stability distance L(T, P, w) (eqs. 21/22, docs/physics.md 6) on the paper's bilinear curve.
//
// In the plane x = T0/T, y = ln(P/P0), with u = x - f(w), the stability field is y > 35 (f - x) and
// y > 7.5 (f - x): the intersection of two half-planes, so the distance from a state point to its boundary is
// the smaller of the distances to the two lines. Zone I is the side nearer the 35-line, Zone II the side
// nearer the 7.5-line (in true distance); they meet on the bisector of the kink, y = k u with
// k = (35/|n1| - 7.5/|n2|)/(1/|n2| - 1/|n1|) = 0.0807 (|n1| = sqrt(35^2+1), |n2| = sqrt(7.5^2+1)).
// Zone III (P <= P_eq): L = 0. The zones are the same for every normalisation; only the value differs:
//   published: eq. 22 as printed (rounded coefficients; the paper's own; docs/physics.md's reference table),
//   exact:     eq. 21 (Zone I divided by sqrt(3.5^2 + 1), unrounded),
//   geometric: the true Euclidean distance (Zone I divided by sqrt(35^2 + 1)).
// Zone II divides by sqrt(7.5^2 + 1) in all three (published rounds it). Only "geometric" is continuous across
// the I/II bisector (published and exact jump up ~9.6x from Zone II to Zone I). The rounded coefficients of
// "published" do not vanish on the equilibrium line: it is clamped at 0 (slightly negative just inside the
// field for T >= T0) and, below T0, jumps from 0 to a small positive value at P_eq.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/enums.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/equilibrium.hpp"

namespace thmc {

enum class Zone : Code { I, II, III };
enum class Normalisation : Code { published, exact, geometric };

template <>
struct EnumTable<Zone> {
  static constexpr const char* name = "Zone";
  static constexpr const char* doc = "Stability zone of a state point (eqs. 21/22): I nearer the hydrate-liquid-water line, II nearer the hydrate-ice line, III outside the stability field (P <= P_eq, L = 0).";
  static constexpr std::array<EnumName<Zone>, 3> values{{{"I", Zone::I}, {"II", Zone::II}, {"III", Zone::III}}};
};

template <>
struct EnumTable<Normalisation> {
  static constexpr const char* name = "Normalisation";
  static constexpr const char* doc = "Reading of eqs. 21/22 for the stability distance L: 'published' (eq. 22 as printed, the paper's own), 'exact' (eq. 21 unrounded) or 'geometric' (true Euclidean distance). docs/physics.md section 6.";
  static constexpr std::array<EnumName<Normalisation>, 3> values{{{"published", Normalisation::published}, {"exact", Normalisation::exact}, {"geometric", Normalisation::geometric}}};
};

/// The reading of L that every default argument and option takes: geometric. It is the only reading
/// continuous across the Zone I/II boundary, and the one that reproduces the paper's DEM yields at 0-3 wt%
/// with alpha_s = 30 (examples/dem/REPORT.md, "Paper scale"; docs/physics.md 6). "published" (eq. 22 as
/// printed, the paper's reference values) is ~9.3x larger on L and needs alpha_s ~ 3 for the same yields.
inline constexpr Normalisation default_normalisation = Normalisation::geometric;

/// Stability distance and its zone.
template <class Real>
struct Stability {
  Real distance;  ///< L [-], 0 in Zone III
  Zone zone;
};

/// L restricted to one zone: L = max(0, offset + slope * ln(P/P0)).
template <class Real>
struct DistanceLine {
  Real offset;  ///< [-], depends on T and w
  Real slope;   ///< [-], coefficient of ln(P/P0)
};

namespace unchecked {

/// Slope k of the I/II zone boundary y = k (x - f(w)), the bisector of the kink [-].
template <class Real>
THMC_HD inline Real zone_bisector_slope() noexcept {
  const Real n1 = std::sqrt(Real(35 * 35 + 1)), n2 = std::sqrt(Real(57.25L));
  return (Real(35) / n1 - Real(7.5L) / n2) / (Real(1) / n2 - Real(1) / n1);
}

/// Pressure on the I/II zone boundary at temperature T [K] [Pa]; inside the field only where T < T0(w).
template <class Real>
THMC_HD inline Real zone_boundary_pressure(Real temperature, Real salinity) noexcept {
  const Real u = Real(PaperCurve::reference_temperature) / temperature - salinity_factor(salinity);
  return Real(PaperCurve::reference_pressure) * std::exp(zone_bisector_slope<Real>() * u);
}

/// Zone of (T [K], P [Pa], w [wt%]): III if P <= P_eq, else the zone of the nearer boundary line (I on a tie).
template <class Real>
THMC_HD inline Zone stability_zone(Real temperature, Real pressure, Real salinity) noexcept {
  const Real u = Real(PaperCurve::reference_temperature) / temperature - salinity_factor(salinity);
  const Real y = std::log(pressure / Real(PaperCurve::reference_pressure));
  const Real n1 = y + Real(35) * u, n2 = y + Real(7.5L) * u;  // signed distances times the line normals
  if (!(n1 > Real(0) && n2 > Real(0))) return Zone::III;
  return n1 * std::sqrt(Real(57.25L)) <= n2 * std::sqrt(Real(35 * 35 + 1)) ? Zone::I : Zone::II;
}

/// L as an affine function of ln(P/P0) inside zone I or II (eq. 21, eq. 22 as printed, or geometric).
template <class Real>
THMC_HD inline DistanceLine<Real> distance_line(Real temperature, Real salinity, Zone zone,
                                               Normalisation normalisation) noexcept {
  const Real x = Real(PaperCurve::reference_temperature) / temperature;
  if (normalisation == Normalisation::published) {  // eq. 22
    const Real r = salinity / Real(seawater_salinity);
    if (zone == Zone::I)
      return {Real(9.615L) * (x - Real(1)) - (Real(5.673e-3L) * r + Real(2.4e-2L)) * r, Real(0.27L)};
    return {Real(0.991L) * (x - Real(1)) - (Real(5.848e-4L) * r + Real(2.508e-3L)) * r, Real(0.132L)};
  }
  const Real u = x - salinity_factor(salinity);
  if (zone == Zone::I) {  // eq. 21 (exact) or the true distance (geometric)
    const Real norm = normalisation == Normalisation::exact ? std::sqrt(Real(13.25L)) : std::sqrt(Real(1226));
    return {Real(35) * u / norm, Real(1) / norm};
  }
  const Real norm = std::sqrt(Real(57.25L));
  return {Real(7.5L) * u / norm, Real(1) / norm};
}

/// Stability distance L [-] and zone (eqs. 21/22).
template <class Real>
THMC_HD inline Stability<Real> stability(Real temperature, Real pressure, Real salinity,
                                        Normalisation normalisation = default_normalisation) noexcept {
  const Zone zone = unchecked::stability_zone(temperature, pressure, salinity);
  if (zone == Zone::III) return {Real(0), Zone::III};
  const DistanceLine<Real> line = unchecked::distance_line(temperature, salinity, zone, normalisation);
  const Real L = line.offset + line.slope * std::log(pressure / Real(PaperCurve::reference_pressure));
  return {L > Real(0) ? L : Real(0), zone};
}

/// Stability distance L [-] only (eqs. 21/22).
template <class Real>
THMC_HD inline Real stability_distance(Real temperature, Real pressure, Real salinity,
                                       Normalisation normalisation = default_normalisation) noexcept {
  return unchecked::stability(temperature, pressure, salinity, normalisation).distance;
}

}  // namespace unchecked

namespace detail {
template <class Real>
void require_state(Real temperature, Real pressure, Real salinity) {
  require_temperature(temperature);
  require_pressure(pressure);
  require_salinity(salinity);
}
inline void require_normalisation(Normalisation normalisation) { require_named("normalisation", normalisation); }
}  // namespace detail

/// Zone of (T [K], P [Pa], w [wt%]). Checked.
template <class Real>
Zone stability_zone(Real temperature, Real pressure, Real salinity) {
  detail::require_state(temperature, pressure, salinity);
  return unchecked::stability_zone(temperature, pressure, salinity);
}

/// Stability distance L [-] and zone (eqs. 21/22). Checked.
template <class Real>
Stability<Real> stability(Real temperature, Real pressure, Real salinity,
                          Normalisation normalisation = default_normalisation) {
  detail::require_state(temperature, pressure, salinity);
  detail::require_normalisation(normalisation);
  const Stability<Real> s = unchecked::stability(temperature, pressure, salinity, normalisation);
  detail::require_finite_result("stability", s.distance);  // L grows as 1/T: overflows for T near 0
  return s;
}

/// Pressure on the Zone I / II boundary at T [K] and w [wt%] (Pa). Checked: T > 0, w in range,
/// and a finite result (exp overflows for T near 0).
template <class Real>
Real zone_boundary_pressure(Real temperature, Real salinity) {
  detail::require_temperature(temperature);
  detail::require_salinity(salinity);
  return detail::finite_result("zone_boundary_pressure", unchecked::zone_boundary_pressure(temperature, salinity));
}

/// Stability distance L [-] (eqs. 21/22). Checked.
template <class Real>
Real stability_distance(Real temperature, Real pressure, Real salinity,
                        Normalisation normalisation = default_normalisation) {
  return stability(temperature, pressure, salinity, normalisation).distance;
}

}  // namespace thmc
