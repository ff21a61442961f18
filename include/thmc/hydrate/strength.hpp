// thmc: hydrate strength and modulus from the stability distance L (eqs. 16, 17, 23, docs/physics.md 7).
//
// The correlations are in MPa; every interface here is in Pa. Tensile strength (eq. 23): sigma_t = P - s,
// where s solves P - s = alpha_s 69.38 MPa L(T, s, w) in (P_eq, P). Inside one zone L = A + B ln(s/P0),
// whose root is s = beta omega(xi), beta = K B, xi = ln(P0/beta) + (P - K A)/beta, K = alpha_s 69.38 MPa,
// omega the Wright omega function (omega + ln omega = xi, omega = W0(e^xi)); its argument is always
// positive, so only the principal branch, away from the branch point, is needed.
// Where L jumps (published/exact across the I/II bisector, published at P_eq below T0) the residual
// P - s - K L(s) changes sign without passing through 0: s is then the jump point, sup{s : residual > 0},
// which is also where bisection converges.
#pragma once

#include <cmath>
#include <limits>

#include "thmc/config.hpp"
#include "thmc/enums.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/equilibrium.hpp"
#include "thmc/hydrate/stability.hpp"
#include "thmc/math/roots.hpp"

namespace thmc {

inline constexpr double hydrate_strength_slope = 69.38e6;     ///< q_max / L of eq. 16 [Pa]
inline constexpr double hydrate_modulus_slope = 888.78e6;     ///< dE50/dL of eq. 17 [Pa]
inline constexpr double hydrate_modulus_intercept = 150.49e6;  ///< E50 at L = 0 of eq. 17 [Pa]

/// How tensile_strength solves eq. 23 (all give the same s; kept selectable for benchmarks).
enum class TensileSolver : Code { closed_form, newton, bisection, brent };

template <>
struct EnumTable<TensileSolver> {
  static constexpr const char* name = "TensileSolver";
  static constexpr const char* doc = "How eq. 23 is solved for the tensile strength (all give the same s).";
  static constexpr std::array<EnumName<TensileSolver>, 4> values{{{"closed_form", TensileSolver::closed_form}, {"newton", TensileSolver::newton}, {"bisection", TensileSolver::bisection}, {"brent", TensileSolver::brent}}};
};

/// Solution of eq. 23 for the tensile strength.
template <class Real>
struct TensileSolution {
  Real tensile_strength;  ///< sigma_t = P - s [Pa], 0 outside the stability field
  Real failure_stress;    ///< s = sigma_t,f, the minor principal stress at tensile failure [Pa]
  Zone zone;              ///< zone whose L is active just above s (III outside the stability field)
  int iterations;         ///< Wright-omega iterations (closed form) or residual evaluations (iterative)
  math::RootStatus status;
};

/// Wright omega value and the iterations used.
template <class Real>
struct WrightOmega {
  Real value;       ///< omega(xi) > 0 [-]
  int iterations;   ///< Fritsch-Shafer-Crowley steps
  bool converged;
};

namespace unchecked {

/// omega(xi): the w > 0 with w + ln w = xi (= W0(e^xi)), any finite xi. Series for very negative xi, else a
/// starting guess refined by Fritsch-Shafer-Crowley steps (quartic); stops once a step is below eps^(1/4)/8
/// relative (the next error is then below eps).
template <class Real>
THMC_HD inline WrightOmega<Real> wright_omega_solve(Real xi) noexcept {
  const Real eps = std::numeric_limits<Real>::epsilon();
  Real w;
  if (xi <= Real(-2)) {
    const Real t = std::exp(xi);  // w = t - t^2 + 3/2 t^3 - 8/3 t^4 + 125/24 t^5 - ...
    if (t <= Real(0.25L) * std::cbrt(eps)) return {t * (Real(1) - t * (Real(1) - Real(1.5L) * t)), 0, true};
    w = t * (Real(1) - t * (Real(1) - t * (Real(1.5L) - t * (Real(8) / Real(3) - t * Real(125) / Real(24)))));
  } else if (xi <= Real(1)) {
    const Real d = xi - Real(1);  // Taylor series about xi = 1, omega(1) = 1
    w = Real(1) + d * (Real(0.5L) + d * (Real(1) / Real(16) - d / Real(192)));
  } else {
    const Real l = std::log(xi);
    w = xi - l + l / xi;
    // Beyond 1/eps the next term of the series, l (l - 2) / (2 xi^2), is below rounding of w, and
    // the iteration's q ~ 4 xi would overflow near the largest finite xi: w is the answer.
    if (xi > Real(1) / eps) return {w, 0, true};
  }
  const Real stop = Real(0.125L) * std::sqrt(std::sqrt(eps));
  for (int n = 1; n <= 16; ++n) {
    const Real r = xi - w - std::log(w);
    const Real h = Real(1) + w, rh = r / h;
    const Real qh = Real(2) * (h + Real(2) / Real(3) * r);  // q/h, q = 2 h (h + 2r/3); scaled: no overflow
    const Real next = w * (Real(1) + rh * (qh - rh) / (qh - Real(2) * rh));
    const bool done = std::fabs(next - w) <= stop * next;
    w = next;
    if (done) return {w, n, true};
  }
  return {w, 16, false};
}

/// omega(xi) [-], see wright_omega_solve.
template <class Real>
THMC_HD inline Real wright_omega(Real xi) noexcept {
  return unchecked::wright_omega_solve(xi).value;
}

/// Peak deviator stress of pure hydrate q_max = 69.38 MPa L [Pa] (eq. 16).
template <class Real>
THMC_HD inline Real peak_deviator_stress(Real stability_distance) noexcept {
  return Real(hydrate_strength_slope) * stability_distance;
}

/// Secant modulus E50 = 888.78 MPa L + 150.49 MPa [Pa] (eq. 17).
template <class Real>
THMC_HD inline Real secant_modulus(Real stability_distance) noexcept {
  return Real(hydrate_modulus_slope) * stability_distance + Real(hydrate_modulus_intercept);
}

/// Bond compressive strength sigma_c = alpha_s q_max(L(T, P, w)) [Pa] (eq. 23, first line).
template <class Real>
THMC_HD inline Real compressive_strength(Real temperature, Real pressure, Real salinity, Real alpha_s,
                                         Normalisation normalisation = default_normalisation) noexcept {
  const Real L = unchecked::stability_distance(temperature, pressure, salinity, normalisation);
  return alpha_s * unchecked::peak_deviator_stress(L);
}

/// Residual of eq. 23 (second line), P - s - alpha_s q_max(L(T, s, w)) [Pa], and its derivative in s [-].
template <class Real>
THMC_HD inline Real tensile_residual(Real temperature, Real pressure, Real salinity, Real alpha_s,
                                     Normalisation normalisation, Real s, Real& derivative) noexcept {
  const Stability<Real> st = unchecked::stability(temperature, s, salinity, normalisation);
  const Real strength = alpha_s * unchecked::peak_deviator_stress(st.distance);
  derivative = Real(-1);
  if (st.distance > Real(0)) {
    const Real slope = unchecked::distance_line(temperature, salinity, st.zone, normalisation).slope;
    derivative -= alpha_s * unchecked::peak_deviator_stress(slope) / s;
  }
  return pressure - s - strength;
}

}  // namespace unchecked

namespace detail {

// Eq. 23 in closed form: the zone of P first, then (only below T0(w), from Zone I) Zone II.
template <class Real>
THMC_HD inline TensileSolution<Real> tensile_closed_form(Real temperature, Real pressure, Real salinity, Real alpha_s,
                                                         Normalisation normalisation) noexcept {
  const Real P0 = Real(PaperCurve::reference_pressure);
  const Real K = alpha_s * unchecked::peak_deviator_stress(Real(1));
  const Stability<Real> top = unchecked::stability(temperature, pressure, salinity, normalisation);
  if (!(top.distance > Real(0))) return {Real(0), pressure, Zone::III, 0, math::RootStatus::converged};
  const Real p_eq = unchecked::equilibrium_pressure(temperature, salinity);
  const Real p_bisector = unchecked::zone_boundary_pressure(temperature, salinity);
  int iterations = 0;
  Zone zone = top.zone;
  Real s_hi = pressure;
  for (int piece = 0; piece < 2; ++piece) {
    const bool zone_ii_below = zone == Zone::I && p_bisector > p_eq;
    const Real s_lo = zone_ii_below ? std::fmin(p_bisector, s_hi) : p_eq;
    const DistanceLine<Real> line = unchecked::distance_line(temperature, salinity, zone, normalisation);
    auto residual = [&](Real s) {
      const Real L = line.offset + line.slope * std::log(s / P0);
      return pressure - s - K * (L > Real(0) ? L : Real(0));
    };
    if (piece == 1 && residual(s_hi) >= Real(0))  // L jumps across the bisector: s is the jump point
      return {pressure - s_hi, s_hi, Zone::I, iterations, math::RootStatus::converged};
    if (residual(s_lo) > Real(0)) {  // a true root inside (s_lo, s_hi)
      const Real beta = K * line.slope;
      const Real xi = std::log(P0 / beta) + (pressure - K * line.offset) / beta;
      const WrightOmega<Real> om = unchecked::wright_omega_solve(xi);
      iterations += om.iterations;
      const Real s = std::fmin(std::fmax(beta * om.value, s_lo), s_hi);
      return {pressure - s, s, zone, iterations,
              om.converged ? math::RootStatus::converged : math::RootStatus::max_iterations};
    }
    if (!zone_ii_below)  // L jumps from 0 at P_eq: s = P_eq
      return {pressure - s_lo, s_lo, zone, iterations, math::RootStatus::converged};
    zone = Zone::II;
    s_hi = s_lo;
  }
  return {pressure - s_hi, s_hi, Zone::I, iterations, math::RootStatus::converged};  // not reached
}

}  // namespace detail

namespace unchecked {

/// Bond tensile strength by eq. 23 (second line) with the chosen solver [Pa]; s and the iterations used too.
template <class Real>
THMC_HD inline TensileSolution<Real> solve_tensile_strength(Real temperature, Real pressure, Real salinity,
                                                            Real alpha_s, Normalisation normalisation,
                                                            TensileSolver solver) noexcept {
  if (solver == TensileSolver::closed_form)
    return detail::tensile_closed_form(temperature, pressure, salinity, alpha_s, normalisation);
  const Stability<Real> top = unchecked::stability(temperature, pressure, salinity, normalisation);
  if (!(top.distance > Real(0))) return {Real(0), pressure, Zone::III, 0, math::RootStatus::converged};
  const Real eps = std::numeric_limits<Real>::epsilon();
  const Real lo = unchecked::equilibrium_pressure(temperature, salinity) * (Real(1) - Real(8) * eps);  // residual > 0
  const int budget = 400;
  auto residual = [&](Real s) {
    Real d;
    return unchecked::tensile_residual(temperature, pressure, salinity, alpha_s, normalisation, s, d);
  };
  math::RootResult<Real> r;
  if (solver == TensileSolver::newton) {
    auto fdf = [&](Real s, Real& f, Real& df) {
      f = unchecked::tensile_residual(temperature, pressure, salinity, alpha_s, normalisation, s, df);
    };
    // Start from one Newton step in ln s off s = P: the residual is concave in ln s, so this stays >= root.
    const Real K = alpha_s * unchecked::peak_deviator_stress(Real(1));
    const Real B = unchecked::distance_line(temperature, salinity, top.zone, normalisation).slope;
    const Real x0 = pressure * std::exp(-K * top.distance / (pressure + K * B));
    r = math::newton_bracketed(fdf, lo, pressure, x0, Real(8) * eps, budget);
  } else if (solver == TensileSolver::bisection) {
    r = math::bisect(residual, lo, pressure, Real(2) * eps, budget);
  } else {
    r = math::brent(residual, lo, pressure, Real(2) * eps, budget);
  }
  const Zone zone = unchecked::stability_zone(temperature, r.root * (Real(1) + Real(16) * eps), salinity);
  return {pressure - r.root, r.root, zone, r.evaluations, r.status};
}

/// Bond tensile strength sigma_t = P - s [Pa] (eq. 23, second line), closed form.
template <class Real>
THMC_HD inline Real tensile_strength(Real temperature, Real pressure, Real salinity, Real alpha_s,
                                     Normalisation normalisation = default_normalisation) noexcept {
  return detail::tensile_closed_form(temperature, pressure, salinity, alpha_s, normalisation).tensile_strength;
}

}  // namespace unchecked

namespace detail {
template <class Real>
void require_strength_inputs(Real temperature, Real pressure, Real salinity, Real alpha_s,
                             Normalisation normalisation) {
  require_state(temperature, pressure, salinity);
  require_positive("alpha_s", alpha_s, "");
  require_normalisation(normalisation);
}
inline void require_tensile_solver(TensileSolver solver) { require_named("tensile solver", solver); }
}  // namespace detail

/// omega(xi) [-] (Wright omega, W0(e^xi)). Checked.
template <class Real>
Real wright_omega(Real xi) {
  detail::require_finite("xi", xi, "");
  return detail::finite_result("wright_omega", unchecked::wright_omega(xi));
}

/// q_max = 69.38 MPa L [Pa] (eq. 16). Checked.
template <class Real>
Real peak_deviator_stress(Real stability_distance) {
  detail::require_non_negative("stability distance L", stability_distance, "");
  return detail::finite_result("peak_deviator_stress", unchecked::peak_deviator_stress(stability_distance));
}

/// E50 = 888.78 MPa L + 150.49 MPa [Pa] (eq. 17). Checked.
template <class Real>
Real secant_modulus(Real stability_distance) {
  detail::require_non_negative("stability distance L", stability_distance, "");
  return detail::finite_result("secant_modulus", unchecked::secant_modulus(stability_distance));
}

/// sigma_c [Pa] (eq. 23). Checked.
template <class Real>
Real compressive_strength(Real temperature, Real pressure, Real salinity, Real alpha_s,
                          Normalisation normalisation = default_normalisation) {
  detail::require_strength_inputs(temperature, pressure, salinity, alpha_s, normalisation);
  return detail::finite_result("compressive_strength", unchecked::compressive_strength(temperature, pressure, salinity,
                                                                                  alpha_s, normalisation));
}

/// sigma_t, s and the solver's work (eq. 23). Checked.
template <class Real>
TensileSolution<Real> solve_tensile_strength(Real temperature, Real pressure, Real salinity, Real alpha_s,
                                             Normalisation normalisation = default_normalisation,
                                             TensileSolver solver = TensileSolver::closed_form) {
  detail::require_strength_inputs(temperature, pressure, salinity, alpha_s, normalisation);
  detail::require_tensile_solver(solver);
  const TensileSolution<Real> s =
      unchecked::solve_tensile_strength(temperature, pressure, salinity, alpha_s, normalisation, solver);
  detail::require_finite_result("solve_tensile_strength", s.tensile_strength);
  detail::require_finite_result("solve_tensile_strength", s.failure_stress);
  return s;
}

/// sigma_t [Pa] (eq. 23), closed form. Checked.
template <class Real>
Real tensile_strength(Real temperature, Real pressure, Real salinity, Real alpha_s,
                      Normalisation normalisation = default_normalisation) {
  detail::require_strength_inputs(temperature, pressure, salinity, alpha_s, normalisation);
  return detail::finite_result("tensile_strength",
                               unchecked::tensile_strength(temperature, pressure, salinity, alpha_s, normalisation));
}

}  // namespace thmc
