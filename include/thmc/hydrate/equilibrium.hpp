// thmc: methane-hydrate phase equilibrium P_eq(T, w) and its inverse T_eq(P, w).
//
// The curve is a policy type: PaperCurve (the paper's bilinear fit, eqs. 15, 18-20, docs/physics.md 6) is the
// default; MoridisCurve (Moridis 2003, pure water, docs/physics.md 10) is an independent anchor.
// A curve provides, in SI units (Pa, K; salinity w in wt% NaCl):
//   static THMC_HD Real pressure(Real T, Real w) noexcept;     equilibrium pressure [Pa]
//   static THMC_HD Real temperature(Real P, Real w) noexcept;  equilibrium temperature [K]
//   static void check_temperature(Real T, Real w);             host: throws outside its validity range
//   static void check_pressure(Real P, Real w);
#pragma once

#include <cmath>
#include <limits>

#include "thmc/config.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/domain.hpp"
#include "thmc/math/roots.hpp"

namespace thmc {

/// NaCl saturation in water [wt%]: the largest salinity accepted.
inline constexpr double nacl_saturation_salinity = 26.4;
/// Average seawater salinity w0 [wt%] of eqs. 19/20.
inline constexpr double seawater_salinity = 3.0;

namespace unchecked {

/// Salinity factor f(w) = a/a0 = b/b0 [-] (eqs. 19/20).
template <class Real>
THMC_HD inline Real salinity_factor(Real salinity) noexcept {
  const Real r = salinity / Real(seawater_salinity);
  return Real(1) + (Real(0.00253L) + Real(0.00059L) * r) * r;
}

}  // namespace unchecked

/// The paper's bilinear curve in x = T0/T, y = ln(P/P0): y = 35 (f - x) for x <= f (hydrate-liquid water),
/// y = 7.5 (f - x) for x > f (hydrate-ice) (eqs. 15/18, branches as corrected in docs/physics.md 6).
struct PaperCurve {
  static constexpr double reference_pressure = 2.23e6;    ///< P0 [Pa]
  static constexpr double reference_temperature = 273.0;  ///< T0 [K]
  static constexpr double liquid_slope = 35.0;            ///< a0 [-], branch T >= T0(w)
  static constexpr double ice_slope = 7.5;                ///< b0 [-], branch T < T0(w)

  /// y_eq = ln(P_eq/P0) [-] at temperature T [K] (eq. 18).
  template <class Real>
  static THMC_HD Real log_pressure_ratio(Real temperature, Real salinity) noexcept {
    const Real u = Real(reference_temperature) / temperature - unchecked::salinity_factor(salinity);
    return -(u <= Real(0) ? Real(liquid_slope) : Real(ice_slope)) * u;
  }
  /// P_eq [Pa] (eq. 18).
  template <class Real>
  static THMC_HD Real pressure(Real temperature, Real salinity) noexcept {
    return Real(reference_pressure) * std::exp(log_pressure_ratio(temperature, salinity));
  }
  /// T_eq [K]: exact inverse of eq. 18; +infinity at and above the pressure where x reaches 0.
  template <class Real>
  static THMC_HD Real temperature(Real pressure, Real salinity) noexcept {
    const Real y = std::log(pressure / Real(reference_pressure));
    const Real x = unchecked::salinity_factor(salinity) - y / (y >= Real(0) ? Real(liquid_slope) : Real(ice_slope));
    return x > Real(0) ? Real(reference_temperature) / x : std::numeric_limits<Real>::infinity();
  }
  /// Largest pressure with a finite equilibrium temperature, P0 exp(35 f(w)) [Pa].
  template <class Real>
  static THMC_HD Real max_pressure(Real salinity) noexcept {
    return Real(reference_pressure) * std::exp(Real(liquid_slope) * unchecked::salinity_factor(salinity));
  }
  template <class Real>
  static void check_temperature(Real, Real) {}
  template <class Real>
  static void check_pressure(Real pressure, Real salinity) {
    if (!(pressure < max_pressure(salinity)))
      detail::throw_invalid("pressure P", pressure, "Pa", "must be below P0 exp(35 f(w)) for PaperCurve");
  }
};

/// Moridis (2003) pure-water curve, ln(P_eq/MPa) a degree-5 polynomial in T (docs/physics.md 10), one for
/// T <= 271.5 K (ice side) and one for T > 275 K. Its 272-274.5 K polynomial is not given: across the gap
/// the larger of the two is used, i.e. each given polynomial is continued to their single crossing at
/// 273.483 K, 2.6573 MPa (the curve's quadruple point; measured 272.9 K, 2.56 MPa). This keeps P_eq
/// continuous and strictly increasing with one kink, like the bilinear curve. Valid for T in [190, 305] K
/// (the span of the experimental anchor points, which it matches within 6 %); salinity must be 0.
struct MoridisCurve {
  static constexpr double min_temperature = 190.0;  ///< [K]
  static constexpr double max_temperature = 305.0;  ///< [K]

  /// ln(P_eq / 1 MPa) [-] at T [K]. The published coefficients, re-expanded exactly about 290 K and 230 K
  /// (powers of T - 290 and T - 230, 21 digits) so the sum does not cancel catastrophically.
  template <class Real>
  static THMC_HD Real log_pressure_mpa(Real temperature) noexcept {
    const Real t = temperature - Real(290);
    const Real liquid =
        Real(2.77412202581468079L) +
        t * (Real(0.124660491225296255L) +
             t * (Real(0.000806095362763519L) +
                  t * (Real(-0.0000663576428669389L) +
                       t * (Real(-0.000001986358869093205L) + t * Real(8.86065316687571e-8L)))));
    const Real s = temperature - Real(230);
    const Real ice =
        Real(-0.5328588908272429099L) +
        s * (Real(0.03936363041730987735L) +
             s * (Real(-0.00021473342219637291L) +
                  s * (Real(0.000001292987778982523L) +
                       s * (Real(2.269485071776905e-8L) + s * Real(1.09882180475307e-10L)))));
    if (temperature <= Real(271.5)) return ice;
    if (temperature > Real(275)) return liquid;
    return std::fmax(ice, liquid);  // the 271.5-275 K gap, see above
  }
  /// P_eq [Pa]; salinity is ignored (must be 0).
  template <class Real>
  static THMC_HD Real pressure(Real temperature, Real salinity) noexcept {
    THMC_ASSERT(salinity == Real(0));
    (void)salinity;
    return Real(1e6) * std::exp(log_pressure_mpa(temperature));
  }
  /// T_eq [K] by Brent's method on [190, 305] K; NaN when P is outside [P_eq(190 K), P_eq(305 K)].
  template <class Real>
  static THMC_HD Real temperature(Real pressure, Real salinity) noexcept {
    THMC_ASSERT(salinity == Real(0));
    (void)salinity;
    const Real target = std::log(pressure / Real(1e6));
    const auto r = math::brent([target](Real T) { return log_pressure_mpa(T) - target; }, Real(min_temperature),
                               Real(max_temperature), Real(4) * std::numeric_limits<Real>::epsilon(), 200);
    return r.status == math::RootStatus::not_bracketed ? std::numeric_limits<Real>::quiet_NaN() : r.root;
  }
  template <class Real>
  static void check_temperature(Real temperature, Real salinity) {
    detail::require_in_range("temperature T", temperature, Real(min_temperature), Real(max_temperature), "K");
    check_salinity(salinity);
  }
  template <class Real>
  static void check_pressure(Real pressure, Real salinity) {
    detail::require_in_range("pressure P", pressure, MoridisCurve::pressure(Real(min_temperature), Real(0)),
                             MoridisCurve::pressure(Real(max_temperature), Real(0)), "Pa");
    check_salinity(salinity);
  }

private:
  template <class Real>
  static void check_salinity(Real salinity) {
    if (salinity != Real(0))
      detail::throw_invalid("salinity w", salinity, "wt%", "must be 0: MoridisCurve is for pure water");
  }
};

namespace unchecked {

/// Kink temperature T0(w) = T0 / f(w) [K] where the two branches of eq. 18 meet (at P = P0).
template <class Real>
THMC_HD inline Real kink_temperature(Real salinity) noexcept {
  return Real(PaperCurve::reference_temperature) / salinity_factor(salinity);
}

/// Equilibrium pressure P_eq [Pa] at temperature [K] and salinity [wt%] (eqs. 15/18 for PaperCurve).
template <class Curve = PaperCurve, class Real>
THMC_HD inline Real equilibrium_pressure(Real temperature, Real salinity) noexcept {
  return Curve::pressure(temperature, salinity);
}

/// Equilibrium temperature T_eq [K] at pressure [Pa] and salinity [wt%]: inverse of equilibrium_pressure.
template <class Curve = PaperCurve, class Real>
THMC_HD inline Real equilibrium_temperature(Real pressure, Real salinity) noexcept {
  return Curve::temperature(pressure, salinity);
}

}  // namespace unchecked

namespace detail {
template <class Real>
void require_salinity(Real salinity) {
  require_in_range("salinity w", salinity, Real(0), Real(nacl_saturation_salinity), "wt%");
}
}  // namespace detail

/// Salinity factor f(w) [-] (eqs. 19/20). Checked.
template <class Real>
Real salinity_factor(Real salinity) {
  detail::require_salinity(salinity);
  return unchecked::salinity_factor(salinity);
}

/// Kink temperature T0(w) = T0/f(w) [K]. Checked.
template <class Real>
Real kink_temperature(Real salinity) {
  detail::require_salinity(salinity);
  return unchecked::kink_temperature(salinity);
}

/// Equilibrium pressure [Pa] (eqs. 15/18 for PaperCurve). Checked.
template <class Curve = PaperCurve, class Real>
Real equilibrium_pressure(Real temperature, Real salinity) {
  detail::require_temperature(temperature);
  detail::require_salinity(salinity);
  Curve::check_temperature(temperature, salinity);
  return unchecked::equilibrium_pressure<Curve>(temperature, salinity);
}

/// Equilibrium temperature [K]: exact inverse for PaperCurve, bracketed solve for MoridisCurve. Checked.
template <class Curve = PaperCurve, class Real>
Real equilibrium_temperature(Real pressure, Real salinity) {
  detail::require_pressure(pressure);
  detail::require_salinity(salinity);
  Curve::check_pressure(pressure, salinity);
  return unchecked::equilibrium_temperature<Curve>(pressure, salinity);
}

}  // namespace thmc
