#include "analysis.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

YieldPoint structural_yield(const std::vector<double>& p, const std::vector<double>& y, double sign, double p_min,
                            StressAxis axis, bool peaked, double bin, int half_window) {
  YieldPoint out{false, 0, 0};
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p[k] >= p_min && p[k] > 0) lo = std::min(lo, std::log(p[k])), hi = std::max(hi, std::log(p[k]));
  if (!(hi - lo > (2 * half_window + 8) * bin)) return out;  // too short a range for a knee
  const int n = int(std::ceil((hi - lo) / bin));
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0), count(sum);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!(p[k] >= p_min && p[k] > 0)) continue;
    const int b = std::min(n - 1, int((std::log(p[k]) - lo) / bin));
    sum[b] += y[k];
    count[b] += 1;
  }
  // Bin means; empty bins interpolated linearly between their filled neighbours.
  std::vector<double> mean(static_cast<std::size_t>(n));
  int last = -1;
  for (int b = 0; b < n; ++b) {
    if (count[b] == 0) continue;
    mean[b] = sum[b] / count[b];
    if (last < 0)
      for (int k = 0; k < b; ++k) mean[k] = mean[b];
    else
      for (int k = last + 1; k < b; ++k)
        mean[k] = mean[last] +
                               (mean[b] - mean[last]) * double(k - last) / double(b - last);
    last = b;
  }
  for (int k = last + 1; k < n; ++k) mean[k] = mean[last];
  // Centred moving average (window shrinks at the ends).
  std::vector<double> smooth(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    const int a = std::max(0, b - half_window), z = std::min(n - 1, b + half_window);
    double s = 0;
    for (int k = a; k <= z; ++k) s += mean[k];
    smooth[b] = s / double(z - a + 1);
  }
  // Central differences and their maximum, where the smoothing window is complete.
  int best = -1;
  double g_best = -INFINITY;
  std::vector<double> g(static_cast<std::size_t>(n), -INFINITY);
  const int first = half_window + 1, last_bin = n - 2 - half_window;
  for (int b = first; b <= last_bin; ++b) {
    g[b] = sign * (smooth[b + 1] - smooth[b - 1]) / (2 * bin);
    if (axis == StressAxis::linear) g[b] /= std::exp(lo + (b + 0.5) * bin);  // dy/dp' = (dy/d ln p') / p'
    if (g[b] > g_best) g_best = g[b], best = b;
  }
  // A maximum at (within 2 bins of) either end of the range is no knee: the curve is still steepening,
  // or was steepest before the range began.
  if (best < 0 || !(g_best > 0) || best <= first + 1 || (best >= last_bin - 1 && !peaked)) return out;
  // Least-squares parabola g ~ c0 + c1 u + c2 u^2 (u = bin offset) over the bins around the maximum.
  double shift = 0;
  const int a = std::max(first, best - half_window), z = std::min(last_bin, best + half_window);
  if (z - a >= 2) {
    double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0};  // sums of u^k and of g u^k
    for (int k = a; k <= z; ++k) {
      const double u = k - best;
      double uk = 1;
      for (int m = 0; m < 5; ++m, uk *= u) {
        s[m] += uk;
        if (m < 3) t[m] += g[k] * uk;
      }
    }
    // Normal equations [s0 s1 s2; s1 s2 s3; s2 s3 s4] c = t, by Cramer's rule.
    auto det3 = [](double a1, double a2, double a3, double b1, double b2, double b3, double c1, double c2,
                   double c3) { return a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1); };
    const double d = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
    const double c1 = det3(s[0], t[0], s[2], s[1], t[1], s[3], s[2], t[2], s[4]) / d;
    const double c2 = det3(s[0], s[1], t[0], s[1], s[2], t[1], s[2], s[3], t[2]) / d;
    if (c2 < 0) shift = std::clamp(-c1 / (2 * c2), double(a - best), double(z - best));
  }
  out.found = true;
  out.stress = std::exp(lo + (best + 0.5 + shift) * bin);
  out.gradient = g_best;
  return out;
}

Strength shear_strength(const std::vector<double>& eps, const std::vector<double>& q) {
  Strength s{0, 0, 0, 0};
  if (eps.size() < 2) return s;
  const double q0 = q.front(), e0 = eps.front();
  std::size_t peak = 0;
  for (std::size_t k = 0; k < q.size(); ++k)
    if (q[k] - q0 > q[peak] - q0) peak = k;
  s.peak = q[peak];
  s.peak_strain = eps[peak] - e0;
  const double e_end = eps.back() - e0;
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < q.size(); ++k)
    if (eps[k] - e0 >= 0.9 * e_end) sum += q[k], ++n;
  s.residual = n ? sum / n : q.back();
  const double half = 0.5 * (s.peak - q0);
  for (std::size_t k = 1; k <= peak; ++k)
    if (q[k] - q0 >= half) {
      const double t = (half - (q[k - 1] - q0)) / ((q[k] - q0) - (q[k - 1] - q0));
      const double strain = (eps[k - 1] - e0) + t * (eps[k] - eps[k - 1]);
      s.secant_modulus = strain > 0 ? half / strain : 0;
      break;
    }
  return s;
}

}  // namespace dem
