// thmc: bracketed scalar root finders (bisection, safeguarded Newton, Brent).
//
// All solvers take a bracket [lo, hi] (either order) with f(lo) and f(hi) of opposite sign (or
// zero), a relative tolerance on x and an evaluation budget, and return a RootResult: the root, the
// final bracket, the function evaluations used and a status. They never throw (usable in kernels);
// a bad bracket comes back as RootStatus::not_bracketed. The two end points are always evaluated,
// so a budget below 2 still costs 2 evaluations (reported as such). The tolerance is relative only:
// a root at exactly 0 is reached only if f hits 0 (otherwise the budget runs out, reported).
#pragma once

#include <cmath>
#include <limits>

#include "thmc/config.hpp"
#include "thmc/enums.hpp"

namespace thmc::math {

enum class RootStatus : Code { converged, max_iterations, not_bracketed };

template <class Real>
struct RootResult {
  Real root;            ///< best estimate of the root
  Real lo, hi;          ///< final bracket (lo <= root <= hi)
  int evaluations;      ///< calls of f (and f') made
  RootStatus status;
  THMC_HD bool converged() const noexcept { return status == RootStatus::converged; }
};

namespace detail {
template <class Real>
THMC_HD inline bool bracket_small(Real lo, Real hi, Real rel_tol) noexcept {
  const Real scale = std::fmax(std::fabs(lo), std::fabs(hi));
  return (hi - lo) <= rel_tol * scale + std::numeric_limits<Real>::min();
}
// (lo + hi) / 2 without overflow for brackets wider than the largest finite number.
template <class Real>
THMC_HD inline Real midpoint(Real lo, Real hi) noexcept {
  const Real width = hi - lo;
  return std::isfinite(width) ? lo + width / 2 : lo / 2 + hi / 2;
}
template <class Real>
THMC_HD inline void order_bracket(Real& lo, Real& hi, Real& flo, Real& fhi) noexcept {
  if (hi < lo) {
    const Real x = lo, fx = flo;
    lo = hi; flo = fhi;
    hi = x; fhi = fx;
  }
}
template <class Real>
THMC_HD inline bool opposite_or_zero(Real a, Real b) noexcept {
  return (a <= Real(0) && b >= Real(0)) || (a >= Real(0) && b <= Real(0));
}
}  // namespace detail

/// Plain bisection: f(lo), f(hi) of opposite sign. Stops when hi - lo <= rel_tol * max(|lo|,|hi|).
template <class Real, class F>
THMC_HD RootResult<Real> bisect(F&& f, Real lo, Real hi, Real rel_tol, int max_evaluations) noexcept {
  Real flo = f(lo), fhi = f(hi);
  int n = 2;
  detail::order_bracket(lo, hi, flo, fhi);
  if (!detail::opposite_or_zero(flo, fhi)) return {lo, lo, hi, n, RootStatus::not_bracketed};
  if (flo == Real(0)) return {lo, lo, lo, n, RootStatus::converged};
  if (fhi == Real(0)) return {hi, hi, hi, n, RootStatus::converged};
  while (!detail::bracket_small(lo, hi, rel_tol)) {
    if (n >= max_evaluations) return {detail::midpoint(lo, hi), lo, hi, n, RootStatus::max_iterations};
    const Real mid = detail::midpoint(lo, hi);
    if (mid <= lo || mid >= hi) break;  // bracket at floating-point resolution
    const Real fm = f(mid);
    ++n;
    if (fm == Real(0)) return {mid, mid, mid, n, RootStatus::converged};
    if ((fm < Real(0)) == (flo < Real(0))) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return {detail::midpoint(lo, hi), lo, hi, n, RootStatus::converged};
}

/// Newton's method kept inside a bracket: fdf(x, f, df) sets f(x) and f'(x). A step that leaves the
/// bracket (or does not halve it fast enough) is replaced by a bisection step.
/// Stops when the step is below rel_tol * |x| (and stays in the bracket) or f == 0.
template <class Real, class FdF>
THMC_HD RootResult<Real> newton_bracketed(FdF&& fdf, Real lo, Real hi, Real x0, Real rel_tol,
                                          int max_evaluations) noexcept {
  Real flo, fhi, d;
  fdf(lo, flo, d);
  fdf(hi, fhi, d);
  int n = 2;
  detail::order_bracket(lo, hi, flo, fhi);
  if (!detail::opposite_or_zero(flo, fhi)) return {lo, lo, hi, n, RootStatus::not_bracketed};
  if (flo == Real(0)) return {lo, lo, lo, n, RootStatus::converged};
  if (fhi == Real(0)) return {hi, hi, hi, n, RootStatus::converged};
  const bool rising = fhi > Real(0);
  Real x = (x0 > lo && x0 < hi) ? x0 : detail::midpoint(lo, hi);
  Real previous_step = hi - lo;
  while (n < max_evaluations) {
    Real fx, dfx;
    fdf(x, fx, dfx);
    ++n;
    if (fx == Real(0)) return {x, x, x, n, RootStatus::converged};
    if ((fx > Real(0)) == rising) hi = x; else lo = x;
    const Real newton_step = fx / dfx;
    Real next = x - newton_step;
    // A small step that leaves the bracket (f' of the wrong sign: another root) is not convergence.
    if (std::fabs(newton_step) <= rel_tol * std::fabs(x) && next >= lo && next <= hi)
      return {next, lo, hi, n, RootStatus::converged};
    // A step below the resolution of x (next == x): converged as far as Real can tell (rel_tol < eps).
    if (next == x) return {x, lo, hi, n, RootStatus::converged};
    // Bisect when Newton leaves the bracket (NaN and infinite steps included) or does not at
    // least halve the previous step (Numerical Recipes' rtsafe rule).
    if (!(next > lo && next < hi) || std::fabs(next - x) > Real(0.5) * std::fabs(previous_step))
      next = detail::midpoint(lo, hi);
    previous_step = next - x;
    x = next;
    if (std::fabs(previous_step) <= rel_tol * std::fabs(x) || detail::bracket_small(lo, hi, rel_tol))
      return {x, lo, hi, n, RootStatus::converged};
  }
  return {x, lo, hi, n, RootStatus::max_iterations};
}

/// Brent's method (inverse quadratic interpolation, secant, bisection), Brent (1973) ch. 4.
template <class Real, class F>
THMC_HD RootResult<Real> brent(F&& f, Real lo, Real hi, Real rel_tol, int max_evaluations) noexcept {
  Real a = lo, b = hi, fa = f(a), fb = f(b);
  int n = 2;
  if (!detail::opposite_or_zero(fa, fb)) return {lo, lo, hi, n, RootStatus::not_bracketed};
  if (fa == Real(0)) return {a, a, a, n, RootStatus::converged};
  if (fb == Real(0)) return {b, b, b, n, RootStatus::converged};
  Real c = a, fc = fa, d = b - a, e = d;
  const Real eps = std::numeric_limits<Real>::epsilon();
  while (true) {
    if ((fb > Real(0)) == (fc > Real(0))) {
      c = a; fc = fa; d = b - a; e = d;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const Real tol = Real(2) * eps * std::fabs(b) + Real(0.5) * rel_tol * std::fabs(b) +
                     std::numeric_limits<Real>::min();
    const Real m = std::isfinite(c - b) ? Real(0.5) * (c - b) : Real(0.5) * c - Real(0.5) * b;
    const Real blo = b < c ? b : c, bhi = b < c ? c : b;
    if (std::fabs(m) <= tol || fb == Real(0)) return {b, blo, bhi, n, RootStatus::converged};
    if (n >= max_evaluations) return {b, blo, bhi, n, RootStatus::max_iterations};
    if (std::fabs(e) < tol || std::fabs(fa) <= std::fabs(fb)) {
      d = m; e = m;  // bisection
    } else {
      Real p, q, s = fb / fa;
      if (a == c) {  // secant
        p = Real(2) * m * s;
        q = Real(1) - s;
      } else {  // inverse quadratic interpolation
        const Real qa = fa / fc, r = fb / fc;
        p = s * (Real(2) * m * qa * (qa - r) - (b - a) * (r - Real(1)));
        q = (qa - Real(1)) * (r - Real(1)) * (s - Real(1));
      }
      if (p > Real(0)) q = -q; else p = -p;
      if (Real(2) * p < std::fmin(Real(3) * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d; d = p / q;
      } else {
        d = m; e = m;
      }
    }
    a = b; fa = fb;
    b += std::fabs(d) > tol ? d : (m > Real(0) ? tol : -tol);
    fb = f(b);
    ++n;
  }
}

}  // namespace thmc::math

namespace thmc {
template <>
struct EnumTable<math::RootStatus> {
  static constexpr const char* name = "RootStatus";
  static constexpr const char* doc = "Outcome of a bracketed root solve.";
  static constexpr std::array<EnumName<math::RootStatus>, 3> values{{{"converged", math::RootStatus::converged},
                                                                     {"max_iterations", math::RootStatus::max_iterations},
                                                                     {"not_bracketed", math::RootStatus::not_bracketed}}};
};
}  // namespace thmc
