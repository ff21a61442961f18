// thmc: bond stiffness (paper Table 2 bottom, with the corrections of docs/physics.md section 4).
//
// The bond is a bed of parallel springs over the bond disk rho <= R_b = lambda min(r1, r2), of height
//   h(rho) = g + (r1 - sqrt(r1^2 - rho^2)) + (r2 - sqrt(r2^2 - rho^2)),
//   K_nb = int_0^Rb E_b 2 pi rho / h drho,   K_rb = int_0^Rb E_b pi rho^3 / h drho,
//   K_sb = K_nb / (2 (1 + nu_b)),            K_tb = K_rb / (1 + nu_b).
// The slenderness m = g / w_MH (w_MH = 2 R_b) is floored, m_eff = max(m, m_floor): for m <= 0 the
// integrals diverge. m_floor > 0 is a parameter; its natural default is the bond-creation threshold
// m_cri = 0.05 (docs/physics.md section 3), so a bond created at its threshold or closer gets the
// stiffness of a bond of slenderness m_cri.
//
// How the integrals are evaluated (all exact; none is a quadrature):
// - With t = h - g (0 <= t <= p = h1 + h2, the sum of the cap heights), S = r1 + r2 and
//   sigma = S - t = sqrt(r1^2 - rho^2) + sqrt(r2^2 - rho^2), the integrands are rational in t:
//     K_nb = 2 pi E_b int_0^p phi / (g + t) dt,  K_rb = pi E_b int_0^p rho^2 phi / (g + t) dt,
//     phi = rho drho/dt = (sigma^2 - dS)(sigma^2 + dS) / (4 sigma^3),
//     rho^2 = t (2S - t)(sigma - d)(sigma + d) / (4 sigma^2),   d = |r2 - r1|.
//   The logarithmic peak at t = 0 sits in the kernel 1/(g + t); with v = t/p its moments
//   V_k = int_0^1 v^k / (g/p + v) dv are evaluated by a stable recursion (log_kernel_moments).
// - Equal spheres: the numerators are polynomials in t and the result is the short stable form of
//   docs/physics.md section 4 (normal_stiffness_factor, rolling_stiffness_factor).
// - Unequal spheres, thin bonds (p <= S/4): the numerators expanded in powers of t/S (a convergent
//   series, its only singularity at sigma = 0) against the moments V_k; terms are added until the
//   remainder bound is below epsilon (at most 64 terms, typically 5-25).
// - Unequal spheres, thick bonds (p > S/4): the closed form in sigma (the numerators are Laurent
//   polynomials in sigma; partial fractions in sigma and 1/(g + t)), with the logarithm's
//   coefficient taken from the factored numerator so that nothing cancels as g -> 0.
// Measured against long-double quadrature of the defining integrals (double): <= 1e-14 relative,
// typically ~1e-15, for lambda in [1e-10, 1], m in [1e-12, 1e6], r2/r1 in [1, 1e4]; long double
// ~1e-18. float: ~5e-6 relative while K_rb / (E_b (r1 + r2)^3) ~ lambda^4 stays a normal float
// (lambda >~ 1e-8).
#pragma once

#include <cfloat>
#include <cmath>
#include <type_traits>

#include "thmc/bond/geometry.hpp"
#include "thmc/config.hpp"
#include "thmc/error.hpp"

namespace thmc {

/// The four bond stiffnesses (Table 2, bottom).
template <class Real>
struct BondStiffness {
  Real normal;    ///< K_nb (N/m)
  Real shear;     ///< K_sb (N/m)
  Real rolling;   ///< K_rb (N m/rad)
  Real twisting;  ///< K_tb (N m/rad)
};

/// The two bond stiffnesses a bond stores; K_sb and K_tb follow from them and nu_b.
template <class Real>
struct BondSpringStiffness {
  Real normal;   ///< K_nb (N/m)
  Real rolling;  ///< K_rb (N m/rad)
};

/// k-node Gauss-Legendre rule on [0, 1] (nodes ascending, weights summing to 1), for
/// bond_stiffness_gauss_legendre. Build it once with make_gauss_legendre_rule.
template <class Real, int K>
struct GaussLegendreRule {
  static_assert(K >= 1, "a Gauss-Legendre rule needs at least one node");
  Real node[K];    ///< abscissae in (0, 1) (-)
  Real weight[K];  ///< weights (-)
};

/// m_cri = 0.05, the natural slenderness floor (the bond-creation threshold, docs/physics.md section 3).
template <class Real>
THMC_HD constexpr Real default_slenderness_floor() noexcept {
  return Real(0.05);
}

namespace detail {

template <class Real>
THMC_HD constexpr Real stiffness_pi() noexcept {
  return Real(3.141592653589793238462643383279502884L);
}

/// Machine epsilon from <cfloat> (usable in device code, unlike std::numeric_limits without
/// relaxed constexpr).
template <class Real>
THMC_HD constexpr Real stiffness_epsilon() noexcept {
  return std::is_same<Real, float>::value    ? Real(FLT_EPSILON)
         : std::is_same<Real, double>::value ? Real(DBL_EPSILON)
                                             : Real(LDBL_EPSILON);
}

/// Largest number of terms of the thin-bond series (enough for p/S <= 1/4 in long double).
inline constexpr int bond_series_max_terms = 64;

/// Thin bonds (p <= S/4) use the series; thick bonds the closed form in sigma.
template <class Real>
THMC_HD constexpr Real thin_bond_limit() noexcept {
  return Real(0.25);
}

/// V_k = int_0^1 v^k / (ghat + v) dv for k = 0..K (K <= bond_series_max_terms), ghat > 0.
/// ghat <= 1: forward recursion V_k = 1/k - ghat V_{k-1} from V_0 = log1p(1/ghat) (it damps errors);
/// ghat > 1: V_K from the positive series sum_j B(K+1, j+1) y^(j+1), y = 1/(1 + ghat) <= 1/2
/// (1/(ghat + v) expanded in powers of (1 - v) y), then backward V_{k-1} = (1/k - V_k) / ghat.
template <class Real>
THMC_HD inline void log_kernel_moments(Real ghat, int K, Real* V) noexcept {
  THMC_ASSERT(ghat > Real(0) && K >= 0 && K <= bond_series_max_terms);
  if (ghat <= Real(1)) {
    V[0] = std::log1p(Real(1) / ghat);
    for (int k = 1; k <= K; ++k) V[k] = Real(1) / Real(k) - ghat * V[k - 1];
    return;
  }
  if (K == 0) {
    V[0] = std::log1p(Real(1) / ghat);
    return;
  }
  const Real eps = stiffness_epsilon<Real>();
  const Real y = Real(1) / (Real(1) + ghat);
  Real term = y / Real(K + 1);
  Real sum = term;
  for (int j = 0; j < 256 && term > eps * sum / Real(4); ++j) {
    term *= y * Real(j + 1) / Real(K + j + 2);
    sum += term;
  }
  V[K] = sum;
  for (int k = K; k >= 1; --k) V[k - 1] = (Real(1) / Real(k) - V[k]) / ghat;
}

/// Dimensionless bond shape: lengths in units of S = r1 + r2.
template <class Real>
struct BondShape {
  Real sum_radii;   ///< S = r1 + r2 (m)
  Real a;           ///< min(r1, r2) / S (-)
  Real b;           ///< max(r1, r2) / S (-)
  Real d;           ///< |r2 - r1| / S (-)
  Real theta;       ///< p / S, p = h1 + h2 the summed cap heights (-), in (0, 1]
  Real sigma0;      ///< sigma at the bond rim / S (-), = 1 - theta
  Real gap;         ///< g_eff / S (-), g_eff = max(g, m_floor w_MH) > 0
  Real ghat;        ///< g_eff / p (-)
};

template <class Real>
THMC_HD inline BondShape<Real> bond_shape(Real r1, Real r2, Real gap, Real lambda, Real m_floor) noexcept {
  const Real rmin = r1 < r2 ? r1 : r2;
  const Real rmax = r1 < r2 ? r2 : r1;
  const Real rb = unchecked::bond_radius(r1, r2, lambda);
  const Real p = unchecked::cap_height(rmin, rb) + unchecked::cap_height(rmax, rb);  // h1 + h2
  const Real s1 = std::sqrt((rmin - rb) * (rmin + rb));
  const Real s2 = std::sqrt((rmax - rb) * (rmax + rb));
  BondShape<Real> s{};
  s.sum_radii = rmin + rmax;
  s.a = rmin / s.sum_radii;
  s.b = rmax / s.sum_radii;
  s.d = (rmax - rmin) / s.sum_radii;
  s.theta = p / s.sum_radii;
  s.sigma0 = (s1 + s2) / s.sum_radii;
  const Real g_floor = m_floor * unchecked::bond_width(r1, r2, lambda);
  const Real g = gap > g_floor ? gap : g_floor;
  s.gap = g / s.sum_radii;
  s.ghat = g / p;
  return s;
}

/// Coefficients (ascending powers of u = t/S) of the numerators P_n(u) = (sigma^2 - d)(sigma^2 + d)
/// and P_r(u) = u (2 - u)(2a - u)(2b - u) P_n(u), sigma = 1 - u (units of S), so that
/// phi = S P_n / (4 sigma^3) and rho^2 phi = S^3 P_r / (16 sigma^5).
/// (sigma^2 - d = 2a - 2u + u^2, sigma^2 + d = 2b - 2u + u^2; sigma - d = 2a - u, sigma + d = 2b - u.)
template <class Real>
THMC_HD inline void stiffness_numerators(const BondShape<Real>& s, Real* Pn /*[5]*/, Real* Pr /*[9]*/) noexcept {
  const Real f1[3] = {Real(2) * s.a, Real(-2), Real(1)};
  const Real f2[3] = {Real(2) * s.b, Real(-2), Real(1)};
  for (int i = 0; i < 5; ++i) Pn[i] = Real(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Pn[i + j] += f1[i] * f2[j];
  // u (2 - u)(2a - u)(2b - u) = w1 u + w2 u^2 + w3 u^3 - u^4.
  const Real a2 = Real(2) * s.a, b2 = Real(2) * s.b;
  const Real w[5] = {Real(0), Real(2) * a2 * b2, -(a2 * b2 + Real(2) * (a2 + b2)), a2 + b2 + Real(2), Real(-1)};
  for (int i = 0; i < 9; ++i) Pr[i] = Real(0);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) Pr[i + j] += w[i] * Pn[j];
}

/// int_0^1 [P(theta v) / (1 - theta v)^j] / (ghat + v) dv for theta <= 1/4: Taylor coefficients of
/// P(u)/(1 - u)^j (P convolved j times with 1/(1 - u)) against the moments V_k. `first` is the
/// lowest non-zero power of P; terms stop when the bound M binom(k+j-1, j-1) theta^k on the rest
/// is below epsilon times the leading term.
template <class Real>
THMC_HD inline Real thin_bond_series(const Real* P, int degree, int first, int j, Real theta, Real ghat) noexcept {
  const Real eps = stiffness_epsilon<Real>();
  Real magnitude = Real(0);
  for (int i = 0; i <= degree; ++i) magnitude += std::fabs(P[i]);
  Real lead = std::fabs(P[first]);
  for (int i = 0; i < first; ++i) lead *= theta;
  // envelope at k = degree: binom(degree + j - 1, j - 1) theta^degree
  Real envelope = magnitude;
  for (int k = 1; k <= degree; ++k) envelope *= theta * Real(k + j - 1) / Real(k);
  int K = degree;
  while (K < bond_series_max_terms && envelope > eps * lead / Real(16)) {
    ++K;
    envelope *= theta * Real(K + j - 1) / Real(K);
  }
  Real c[bond_series_max_terms + 1];
  for (int k = 0; k <= K; ++k) c[k] = k <= degree ? P[k] : Real(0);
  for (int pass = 0; pass < j; ++pass)
    for (int k = 1; k <= K; ++k) c[k] += c[k - 1];
  Real V[bond_series_max_terms + 1];
  log_kernel_moments(ghat, K, V);
  Real sum = Real(0), power = Real(1);
  for (int k = 0; k <= K; ++k) {
    sum += power * c[k] * V[k];
    power *= theta;
  }
  return sum;
}

/// Dimensionless stiffnesses: K_nb / (E_b S) and K_rb / (E_b S^3).
template <class Real>
struct StiffnessFactors {
  Real normal;
  Real rolling;
};

/// Thick bonds (theta > 1/4, unequal radii): closed form in sigma (units of S).
/// G(sigma) = 4 phi / S = sigma - d^2 sigma^-3,
/// F(sigma) = 16 rho^2 phi / S^3 = -sigma^3 + (1 + d^2) sigma - d^2 (1 + d^2) sigma^-3 + d^4 sigma^-5,
/// integrated against dsigma / (C - sigma), C = 1 + g/S, over [sigma0, 1]. Partial fractions:
/// sigma^k/(C - sigma) = C^k/(C - sigma) - sum_{i<k} C^(k-1-i) sigma^i (k > 0),
/// 1/(sigma^j (C - sigma)) = C^-j/(C - sigma) + sum_{i=1..j} C^(i-j-1) sigma^-i (j > 0),
/// and int dsigma/(C - sigma) = log1p(p/g) = V_0. For g <= p the coefficient of V_0, G(C) or F(C), is
/// evaluated from the factored numerator (F(C) = O(g): the logarithms cancel in it exactly);
/// for g > p the positive powers are integrated in t instead, int (1 - theta v)^k/(ghat + v) dv
/// (binomial sum of V_k), which does not cancel when C >> 1.
template <class Real>
THMC_HD inline StiffnessFactors<Real> thick_bond_closed_form(const BondShape<Real>& s) noexcept {
  const Real pi = stiffness_pi<Real>();
  const Real C = Real(1) + s.gap;
  const Real s0 = s.sigma0, d2 = s.d * s.d;
  // L_i = int sigma^-i dsigma, Q_i = int sigma^i dsigma over [sigma0, 1]; sigma0 < 3/4 here.
  Real L[6];
  L[1] = -std::log(s0);
  Real s0_inv_pow = Real(1) / s0;  // sigma0^(1 - i) for i = 2
  for (int i = 2; i <= 5; ++i) {
    L[i] = (s0_inv_pow - Real(1)) / Real(i - 1);
    s0_inv_pow /= s0;
  }
  const Real Q0 = Real(1) - s0, Q1 = (Real(1) - s0 * s0) / Real(2), Q2 = (Real(1) - s0 * s0 * s0) / Real(3);
  // Non-logarithmic parts R_k = I_k - C^k V_0.
  const Real R1 = -Q0;
  const Real R3 = -(C * C * Q0 + C * Q1 + Q2);
  const Real Ci = Real(1) / C;
  const Real Rm3 = Ci * (Ci * (Ci * L[1] + L[2]) + L[3]);
  const Real Rm5 = Ci * (Ci * (Ci * (Ci * (Ci * L[1] + L[2]) + L[3]) + L[4]) + L[5]);
  StiffnessFactors<Real> out{};
  if (s.ghat <= Real(1)) {
    const Real V0 = std::log1p(Real(1) / s.ghat);
    Real Pn[5], Pr[9];
    stiffness_numerators(s, Pn, Pr);
    const Real u = -s.gap;  // t = -g, where sigma = C
    Real pn = Real(0), pr = Real(0);
    for (int i = 4; i >= 0; --i) pn = pn * u + Pn[i];
    for (int i = 8; i >= 0; --i) pr = pr * u + Pr[i];
    const Real G_C = pn / (C * C * C);
    const Real F_C = pr / (C * C * C * C * C);
    out.normal = Real(2) * pi / Real(4) * (G_C * V0 + R1 - d2 * Rm3);
    out.rolling = pi / Real(16) * (F_C * V0 - R3 + (Real(1) + d2) * R1 - d2 * (Real(1) + d2) * Rm3 + d2 * d2 * Rm5);
  } else {
    Real V[4];
    log_kernel_moments(s.ghat, 3, V);
    const Real th = s.theta;
    const Real I1 = V[0] - th * V[1];
    const Real I3 = V[0] - th * (Real(3) * V[1] - th * (Real(3) * V[2] - th * V[3]));
    const Real Im3 = Ci * Ci * Ci * V[0] + Rm3;
    const Real Im5 = Ci * Ci * Ci * Ci * Ci * V[0] + Rm5;
    out.normal = Real(2) * pi / Real(4) * (I1 - d2 * Im3);
    out.rolling = pi / Real(16) * (-I3 + (Real(1) + d2) * I1 - d2 * (Real(1) + d2) * Im3 + d2 * d2 * Im5);
  }
  return out;
}

template <class Real>
THMC_HD inline StiffnessFactors<Real> unequal_bond_factors(const BondShape<Real>& s) noexcept {
  if (s.theta > thin_bond_limit<Real>()) return thick_bond_closed_form(s);
  const Real pi = stiffness_pi<Real>();
  Real Pn[5], Pr[9];
  stiffness_numerators(s, Pn, Pr);
  StiffnessFactors<Real> out{};
  out.normal = Real(2) * pi / Real(4) * thin_bond_series(Pn, 4, 0, 3, s.theta, s.ghat);
  out.rolling = pi / Real(16) * thin_bond_series(Pr, 8, 1, 5, s.theta, s.ghat);
  return out;
}

template <class Real>
using GaussLegendreWork = typename std::conditional<(sizeof(Real) > sizeof(double)), Real, double>::type;

}  // namespace detail

namespace unchecked {

/// K_nb / (E_b w_MH) for equal spheres (Table 2, corrected prefactor pi E_b D_b / 2; docs/physics.md
/// section 4), stable form: q = 1/(n + sqrt((n-1)(n+1))), x = q/m,
/// (pi/2)(n J0 - m J1) = (pi/2)(n V0 - q V1), m^k J_k = q^k V_k, V_k the moments at ghat = m/q.
/// n = D_b / w_MH >= 1, m = g / w_MH > 0.
template <class Real>
THMC_HD inline Real normal_stiffness_factor(Real n, Real m) noexcept {
  THMC_ASSERT(n >= Real(1) && m > Real(0));
  const Real q = Real(1) / (n + std::sqrt((n - Real(1)) * (n + Real(1))));
  Real V[2];
  detail::log_kernel_moments(m / q, 1, V);
  return detail::stiffness_pi<Real>() / Real(2) * (n * V[0] - q * V[1]);
}

/// K_rb / (E_b w_MH^3) for equal spheres (Table 2, corrected prefactor pi E_b D_b^3 / 16; docs/physics.md
/// section 4), stable form (pi/16)(2 m n^2 J1 - 3 m^2 n J2 + m^3 J3) = (pi/16) q (2 n^2 V1 - 3 n q V2 + q^2 V3).
template <class Real>
THMC_HD inline Real rolling_stiffness_factor(Real n, Real m) noexcept {
  THMC_ASSERT(n >= Real(1) && m > Real(0));
  const Real q = Real(1) / (n + std::sqrt((n - Real(1)) * (n + Real(1))));
  Real V[4];
  detail::log_kernel_moments(m / q, 3, V);
  return detail::stiffness_pi<Real>() / Real(16) * q * (Real(2) * n * n * V[1] - q * (Real(3) * n * V[2] - q * V[3]));
}

/// K_nb / (E_b w_MH) as printed in Table 2 (bracket as printed, prefactor corrected to pi D_b / 2,
/// l = m/n + 1). Cancels catastrophically for thin bonds (large n); kept for comparison only.
template <class Real>
THMC_HD inline Real normal_stiffness_factor_paper_form(Real n, Real m) noexcept {
  const Real l = m / n + Real(1);
  const Real s = std::sqrt(n * n - Real(1)) / n;
  const Real bracket = l * std::log(l - s) + s - l * std::log(l - Real(1)) - Real(1);
  return detail::stiffness_pi<Real>() * n / Real(2) * bracket;
}

/// K_rb / (E_b w_MH^3) as printed in Table 2 (bracket as printed, prefactor corrected to pi D_b^3 / 16).
/// Cancels catastrophically for thin bonds; kept for comparison only.
template <class Real>
THMC_HD inline Real rolling_stiffness_factor_paper_form(Real n, Real m) noexcept {
  const Real l = m / n + Real(1);
  const Real n2 = n * n, n3 = n2 * n;
  const Real root = std::sqrt(n2 - Real(1));
  const Real s = root / n;
  const Real bracket = (Real(1) - (n2 - Real(1)) * root / n3) / Real(3) + (m * m + Real(2) * m * n) / n2 * (Real(1) - s) +
                       (m + n) / (Real(2) * n3) +
                       (m * m * m + Real(3) * m * m * n + Real(2) * m * n2) / n3 * (std::log(l - Real(1)) - std::log(l - s));
  return detail::stiffness_pi<Real>() * n3 / Real(16) * bracket;
}

/// K_sb = K_nb / (2 (1 + nu_b)) (N/m), Table 2 (docs/physics.md section 4).
template <class Real>
THMC_HD inline Real bond_shear_stiffness(Real normal_stiffness, Real nu_b) noexcept {
  return normal_stiffness / (Real(2) * (Real(1) + nu_b));
}

/// K_tb = K_rb / (1 + nu_b) (N m/rad), Table 2 (docs/physics.md section 4).
template <class Real>
THMC_HD inline Real bond_twisting_stiffness(Real rolling_stiffness, Real nu_b) noexcept {
  return rolling_stiffness / (Real(1) + nu_b);
}

/// K_nb (N/m) and K_rb (N m/rad), the two stiffnesses a bond stores (Table 2 bottom, docs/physics.md
/// section 4), from the exact integrals: E_b (Pa), radii r1, r2 (m), surface gap (m, any sign),
/// lambda in (0, 1], m_floor > 0 (-). K_sb and K_tb follow from them and nu_b.
template <class Real>
THMC_HD inline BondSpringStiffness<Real> bond_spring_stiffness(Real E_b, Real r1, Real r2, Real gap, Real lambda,
                                                               Real m_floor = default_slenderness_floor<Real>()) noexcept {
  THMC_ASSERT(E_b > Real(0) && r1 > Real(0) && r2 > Real(0) && lambda > Real(0) && lambda <= Real(1) && m_floor > Real(0));
  if (r1 == r2) {
    const Real w = bond_width(r1, r2, lambda);
    const Real m = gap / w > m_floor ? gap / w : m_floor;
    const Real n = Real(1) / lambda;
    return {E_b * w * normal_stiffness_factor(n, m), E_b * w * w * w * rolling_stiffness_factor(n, m)};
  }
  const detail::BondShape<Real> s = detail::bond_shape(r1, r2, gap, lambda, m_floor);
  const detail::StiffnessFactors<Real> f = detail::unequal_bond_factors(s);
  const Real S = s.sum_radii;
  return {E_b * S * f.normal, E_b * S * S * S * f.rolling};
}

/// The four bond stiffnesses (Table 2 bottom, docs/physics.md section 4) from the exact integrals;
/// nu_b (-) as in bond_shear_stiffness and bond_twisting_stiffness.
template <class Real>
THMC_HD inline BondStiffness<Real> bond_stiffness(Real E_b, Real nu_b, Real r1, Real r2, Real gap, Real lambda,
                                                  Real m_floor = default_slenderness_floor<Real>()) noexcept {
  const BondSpringStiffness<Real> k = bond_spring_stiffness(E_b, r1, r2, gap, lambda, m_floor);
  return {k.normal, bond_shear_stiffness(k.normal, nu_b), k.rolling, bond_twisting_stiffness(k.rolling, nu_b)};
}

/// k-node Gauss-Legendre rule on [0, 1] (Newton on the Legendre recurrence, in double or wider).
template <class Real, int K>
THMC_HD inline GaussLegendreRule<Real, K> make_gauss_legendre_rule() noexcept {
  using W = detail::GaussLegendreWork<Real>;
  const W pi = W(3.141592653589793238462643383279502884L);
  const W eps = detail::stiffness_epsilon<W>();
  GaussLegendreRule<Real, K> rule{};
  for (int i = 0; i < (K + 1) / 2; ++i) {
    W x = std::cos(pi * (W(i) + W(0.75)) / (W(K) + W(0.5)));  // i-th largest root
    W dp = W(1);
    for (int it = 0; it < 100; ++it) {
      W p0 = W(1), p1 = x;
      for (int k = 2; k <= K; ++k) {
        const W p2 = (W(2 * k - 1) * x * p1 - W(k - 1) * p0) / W(k);
        p0 = p1;
        p1 = p2;
      }
      dp = W(K) * (x * p1 - p0) / (x * x - W(1));
      const W step = p1 / dp;
      x -= step;
      if (std::fabs(step) <= W(2) * eps) break;
    }
    const W weight = W(1) / ((W(1) - x * x) * dp * dp);  // (2 / ((1 - x^2) P'^2)) / 2 on [0, 1]
    rule.node[K - 1 - i] = Real((W(1) + x) / W(2));
    rule.node[i] = Real((W(1) - x) / W(2));
    rule.weight[K - 1 - i] = Real(weight);
    rule.weight[i] = Real(weight);
  }
  return rule;
}

/// The same stiffnesses by a K-node Gauss-Legendre rule in u = log(h/g) (t = g expm1(u), which
/// resolves the peak at rho = 0): int_0^p N(t)/(g + t) dt = int_0^log1p(p/g) N(g expm1(u)) du.
/// For the accuracy-versus-cost comparison only: bond_stiffness is exact and cheaper per digit.
/// Measured (double, worst of K_nb, K_rb): m = 0.05: k = 8 ~1e-9, k = 16 ~1e-12 (lambda = 1,
/// unequal radii: rim singularity) to 1e-15; m = 1e-6: k = 16 ~1e-8, k = 32 ~1e-11 to 1e-15.
template <class Real, int K>
THMC_HD inline BondStiffness<Real> bond_stiffness_gauss_legendre(const GaussLegendreRule<Real, K>& rule, Real E_b, Real nu_b,
                                                                 Real r1, Real r2, Real gap, Real lambda,
                                                                 Real m_floor = default_slenderness_floor<Real>()) noexcept {
  const detail::BondShape<Real> s = detail::bond_shape(r1, r2, gap, lambda, m_floor);
  const Real U = std::log1p(Real(1) / s.ghat);
  Real normal = Real(0), rolling = Real(0);
  for (int i = 0; i < K; ++i) {
    const Real t = s.gap * std::expm1(U * rule.node[i]);  // units of S
    const Real sigma = Real(1) - t;
    const Real phi = (sigma * sigma - s.d) * (sigma * sigma + s.d) / (Real(4) * sigma * sigma * sigma);
    const Real rho2 = t * (Real(2) - t) * (sigma - s.d) * (sigma + s.d) / (Real(4) * sigma * sigma);
    normal += rule.weight[i] * phi;
    rolling += rule.weight[i] * rho2 * phi;
  }
  const Real pi = detail::stiffness_pi<Real>();
  const Real S = s.sum_radii;
  BondStiffness<Real> k{};
  k.normal = E_b * S * Real(2) * pi * U * normal;
  k.rolling = E_b * S * S * S * pi * U * rolling;
  k.shear = bond_shear_stiffness(k.normal, nu_b);
  k.twisting = bond_twisting_stiffness(k.rolling, nu_b);
  return k;
}

}  // namespace unchecked

// ---- checked host entry points: validate, then call the unchecked kernel ----

namespace detail {

template <class Real>
void require_stiffness_shape(Real n, Real m) {
  require_finite("n", n, "");
  if (!(n >= Real(1))) throw_invalid("n", n, "", "must be >= 1");
  require_positive("m", m, "");
}

/// The stiffness integrals divide by the summed cap heights h1 + h2 ~ R_b^2 / r and by the floored
/// gap max(g, m_floor w_MH): a lambda so small that the cap heights underflow to 0 (R_b below about
/// 1e-154 r in double), or an m_floor so small that m_floor w_MH underflows, has no representable bond.
template <class Real>
void require_resolvable_bond(Real r1, Real r2, Real lambda, Real m_floor) {
  const Real rb = unchecked::bond_radius(r1, r2, lambda);
  const Real p = unchecked::cap_height(r1, rb) + unchecked::cap_height(r2, rb);
  if (!(p > Real(0) && std::isfinite(p)))
    throw_invalid("lambda", lambda, "",
                  "must be large enough that the bond's cap heights lambda^2 r / 2 do not underflow");
  if (!(m_floor * unchecked::bond_width(r1, r2, lambda) > Real(0)))
    throw_invalid("m_floor", m_floor, "", "must be large enough that m_floor w_MH does not underflow");
}

template <class Real>
void require_bond_stiffness_inputs(Real E_b, Real nu_b, Real r1, Real r2, Real gap, Real lambda, Real m_floor) {
  require_positive("E_b", E_b, "Pa");
  require_in_range("nu_b", nu_b, Real(-1), Real(0.5), "", /*lo_open=*/true);
  require_positive("r1", r1, "m");
  require_positive("r2", r2, "m");
  require_finite("gap", gap, "m");
  require_in_range("lambda", lambda, Real(0), Real(1), "", /*lo_open=*/true);
  require_positive("m_floor", m_floor, "");
  require_resolvable_bond(r1, r2, lambda, m_floor);
}

template <class Real>
BondStiffness<Real> finite_stiffness(const char* function, const BondStiffness<Real>& k) {
  require_finite_result(function, k.normal);
  require_finite_result(function, k.shear);
  require_finite_result(function, k.rolling);
  require_finite_result(function, k.twisting);
  return k;
}

}  // namespace detail

template <class Real>
Real normal_stiffness_factor(Real n, Real m) {
  detail::require_stiffness_shape(n, m);
  return detail::finite_result("normal_stiffness_factor", unchecked::normal_stiffness_factor(n, m));
}

template <class Real>
Real rolling_stiffness_factor(Real n, Real m) {
  detail::require_stiffness_shape(n, m);
  return detail::finite_result("rolling_stiffness_factor", unchecked::rolling_stiffness_factor(n, m));
}

template <class Real>
Real normal_stiffness_factor_paper_form(Real n, Real m) {
  detail::require_stiffness_shape(n, m);
  return detail::finite_result("normal_stiffness_factor_paper_form",
                               unchecked::normal_stiffness_factor_paper_form(n, m));
}

template <class Real>
Real rolling_stiffness_factor_paper_form(Real n, Real m) {
  detail::require_stiffness_shape(n, m);
  return detail::finite_result("rolling_stiffness_factor_paper_form",
                               unchecked::rolling_stiffness_factor_paper_form(n, m));
}

template <class Real>
Real bond_shear_stiffness(Real normal_stiffness, Real nu_b) {
  detail::require_non_negative("normal_stiffness", normal_stiffness, "N/m");
  detail::require_in_range("nu_b", nu_b, Real(-1), Real(0.5), "", /*lo_open=*/true);
  return detail::finite_result("bond_shear_stiffness", unchecked::bond_shear_stiffness(normal_stiffness, nu_b));
}

template <class Real>
Real bond_twisting_stiffness(Real rolling_stiffness, Real nu_b) {
  detail::require_non_negative("rolling_stiffness", rolling_stiffness, "N m/rad");
  detail::require_in_range("nu_b", nu_b, Real(-1), Real(0.5), "", /*lo_open=*/true);
  return detail::finite_result("bond_twisting_stiffness", unchecked::bond_twisting_stiffness(rolling_stiffness, nu_b));
}

template <class Real>
BondStiffness<Real> bond_stiffness(Real E_b, Real nu_b, Real r1, Real r2, Real gap, Real lambda,
                                   Real m_floor = default_slenderness_floor<Real>()) {
  detail::require_bond_stiffness_inputs(E_b, nu_b, r1, r2, gap, lambda, m_floor);
  return detail::finite_stiffness("bond_stiffness",
                                  unchecked::bond_stiffness(E_b, nu_b, r1, r2, gap, lambda, m_floor));
}

template <class Real, int K>
GaussLegendreRule<Real, K> make_gauss_legendre_rule() {
  return unchecked::make_gauss_legendre_rule<Real, K>();
}

template <class Real, int K>
BondStiffness<Real> bond_stiffness_gauss_legendre(const GaussLegendreRule<Real, K>& rule, Real E_b, Real nu_b, Real r1,
                                                  Real r2, Real gap, Real lambda,
                                                  Real m_floor = default_slenderness_floor<Real>()) {
  detail::require_bond_stiffness_inputs(E_b, nu_b, r1, r2, gap, lambda, m_floor);
  return detail::finite_stiffness(
      "bond_stiffness_gauss_legendre",
      unchecked::bond_stiffness_gauss_legendre(rule, E_b, nu_b, r1, r2, gap, lambda, m_floor));
}

}  // namespace thmc
