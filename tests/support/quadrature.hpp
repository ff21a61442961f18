// Test support: reference quadrature in long double, independent of the library's own formulas.
//
// tanh_sinh: the double-exponential rule x = tanh(pi/2 sinh t) on [a, b], step h halved until two
// successive levels agree to rel_tol on every component. It converges double-exponentially for
// integrands analytic inside (a, b), also with algebraic endpoint singularities (sqrt-type rims).
// integrate: the same on `panels` equal sub-intervals, for long intervals.
// The integrand returns std::array<long double, N>, so several integrals share the abscissae.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace thmc_test {

template <std::size_t N>
struct QuadratureResult {
  std::array<long double, N> value{};  ///< the integrals
  long double error = 0;               ///< largest relative change between the last two levels
  int evaluations = 0;                 ///< integrand calls
  bool converged = false;
};

template <std::size_t N, class F>
QuadratureResult<N> tanh_sinh(F&& f, long double a, long double b, long double rel_tol = 2e-18L, int max_level = 10) {
  const long double half_pi = 1.5707963267948966192313216916397514L;
  const long double c = (a + b) / 2, half = (b - a) / 2;
  const long double t_max = 4.0L;  // weight ~1e-36 there: far below long-double resolution
  QuadratureResult<N> r;
  std::array<long double, N> sum{};  // sum of w f over all abscissae so far (step h)
  auto add = [&](long double t) {
    const long double u = half_pi * std::sinh(t);
    const long double ch = std::cosh(u);
    const long double w = half_pi * std::cosh(t) / (ch * ch);
    // distance to the nearer endpoint, 1 - tanh|u| = 2 e / (1 + e), e = exp(-2|u|): no cancellation
    const long double e = std::exp(-2 * std::fabs(u));
    const long double gap = half * (2 * e / (1 + e));
    const long double x = t < 0 ? a + gap : (t > 0 ? b - gap : c);
    const std::array<long double, N> fx = f(x);
    ++r.evaluations;
    for (std::size_t i = 0; i < N; ++i) sum[i] += w * fx[i];
  };
  // level 0: h = 1
  for (int k = -4; k <= 4; ++k) add(static_cast<long double>(k));
  std::array<long double, N> previous{};
  for (std::size_t i = 0; i < N; ++i) previous[i] = half * sum[i];
  long double h = 1;
  for (int level = 1; level <= max_level; ++level) {
    h /= 2;
    for (long double t = h; t <= t_max; t += 2 * h) {
      add(t);
      add(-t);
    }
    std::array<long double, N> current{};
    long double change = 0;
    for (std::size_t i = 0; i < N; ++i) {
      current[i] = half * h * sum[i];
      const long double scale = std::max(std::fabs(current[i]), 1e-300L);
      change = std::max(change, std::fabs(current[i] - previous[i]) / scale);
    }
    r.value = current;
    r.error = change;
    if (level >= 3 && change <= rel_tol) {
      r.converged = true;
      return r;
    }
    previous = current;
  }
  return r;
}

template <std::size_t N, class F>
QuadratureResult<N> integrate(F&& f, long double a, long double b, int panels, long double rel_tol = 2e-18L) {
  QuadratureResult<N> total;
  total.converged = true;
  panels = std::max(panels, 1);
  for (int k = 0; k < panels; ++k) {
    const long double lo = a + (b - a) * k / panels;
    const long double hi = k + 1 == panels ? b : a + (b - a) * (k + 1) / panels;
    const QuadratureResult<N> p = tanh_sinh<N>(f, lo, hi, rel_tol);
    for (std::size_t i = 0; i < N; ++i) total.value[i] += p.value[i];
    total.error = std::max(total.error, p.error);
    total.evaluations += p.evaluations;
    total.converged = total.converged && p.converged;
  }
  return total;
}

}  // namespace thmc_test
