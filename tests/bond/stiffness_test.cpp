#include <thmc/bond/stiffness.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "support/quadrature.hpp"
#include "support/expect_invalid.hpp"

namespace {

using ld = long double;
const ld kPi = 3.141592653589793238462643383279502884L;

// ---- independent reference: the defining integrals by long-double tanh-sinh quadrature ----------
// K_nb / E_b = pi int_0^Y dy / h(y), K_rb / E_b = (pi/2) int_0^Y y dy / h(y)   (y = rho^2, Y = R_b^2),
// h(y) = g + sum_i y / (r_i + sqrt(r_i^2 - y)). The peak at y = 0 has width y_c = g / c0
// (h(y) ~ g + c0 y, c0 = 1/(2 r1) + 1/(2 r2)); y = y_c expm1(s) flattens it: dy = (y_c + y) ds.
struct Reference {
  ld normal;   // K_nb / E_b (m)
  ld rolling;  // K_rb / E_b (m^3)
};

ld bond_height(ld r1, ld r2, ld g, ld y) {
  return g + y / (r1 + std::sqrt(std::max(r1 * r1 - y, ld(0)))) + y / (r2 + std::sqrt(std::max(r2 * r2 - y, ld(0))));
}

Reference reference_stiffness(ld r1, ld r2, ld g, ld lambda) {
  const ld rb = lambda * std::min(r1, r2);
  const ld Y = rb * rb;
  const ld c0 = 1 / (2 * r1) + 1 / (2 * r2);
  const ld yc = g / c0;
  const ld smax = std::log1p(Y / yc);
  auto f = [&](ld s) {
    const ld y = std::min(yc * std::expm1(s), Y);
    const ld jac = yc + y;
    const ld h = bond_height(r1, r2, g, y);
    return std::array<ld, 2>{kPi * jac / h, kPi / 2 * y * jac / h};
  };
  const auto q = thmc_test::integrate<2>(f, 0, smax, static_cast<int>(std::ceil(smax / 2)), 2e-18L);
  EXPECT_TRUE(q.converged);
  return {q.value[0], q.value[1]};
}

// K_rb / E_b of touching spheres (g = 0): integrand pi rho^3 / t(rho) = pi rho / sum_i 1/(r_i + sqrt(r_i^2 - rho^2)).
ld reference_touching_rolling(ld r1, ld r2, ld lambda) {
  const ld rb = lambda * std::min(r1, r2);
  auto f = [&](ld rho) {
    const ld y = rho * rho;
    const ld c = 1 / (r1 + std::sqrt(std::max(r1 * r1 - y, ld(0)))) + 1 / (r2 + std::sqrt(std::max(r2 * r2 - y, ld(0))));
    return std::array<ld, 1>{kPi * rho / c};
  };
  const auto q = thmc_test::tanh_sinh<1>(f, 0, rb, 2e-18L);
  EXPECT_TRUE(q.converged);
  return q.value[0];
}

// Touching equal spheres: int_0^Rb pi rho (r + a) / 2 drho = (pi/2)(r Rb^2 / 2 + (r^3 - a0^3)/3),
// a = sqrt(r^2 - rho^2), a0 = a(Rb); r^3 - a0^3 = (r - a0)(r^2 + r a0 + a0^2), r - a0 = Rb^2 / (r + a0).
ld touching_equal_spheres_rolling(ld r, ld rb) {
  const ld a0 = std::sqrt((r - rb) * (r + rb));
  const ld cube_difference = rb * rb / (r + a0) * (r * r + r * a0 + a0 * a0);
  return kPi / 2 * (r * rb * rb / 2 + cube_difference / 3);
}

ld rel(ld a, ld b) { return std::fabs(a - b) / std::fabs(b); }

constexpr double kE = 1e8;    // Pa
constexpr double kNu = 0.32;  // -
constexpr double kR = 1e-4;   // m

// ---- the reference quadrature itself, against analytic integrals ---------------------------------

TEST(StiffnessQuadrature, TanhSinhMatchesAnalyticIntegrals) {
  // sqrt-type endpoint: int_0^1 sqrt(1 - x^2) dx = pi/4.
  const auto a = thmc_test::tanh_sinh<1>([](ld x) { return std::array<ld, 1>{std::sqrt((1 - x) * (1 + x))}; }, 0, 1);
  EXPECT_TRUE(a.converged);
  EXPECT_LT(rel(a.value[0], kPi / 4), 1e-18L);

  // A logarithmic peak through the same substitution as the bond reference:
  // int_0^1 dy / (g + y + y^2) = (1/D) [log((3 - D)/(3 + D)) - log((1 - D)/(1 + D))], D = sqrt(1 - 4g).
  for (ld g : {1e-14L, 1e-6L, 0.1L}) {
    const ld D = std::sqrt(1 - 4 * g);
    const ld exact = (std::log((3 - D) / (3 + D)) - std::log((4 * g / (1 + D)) / (1 + D))) / D;
    const ld yc = g, smax = std::log1p(1 / yc);
    auto f = [&](ld s) {
      const ld y = std::min(yc * std::expm1(s), ld(1));
      return std::array<ld, 1>{(yc + y) / (g + y + y * y)};
    };
    const auto q = thmc_test::integrate<1>(f, 0, smax, static_cast<int>(std::ceil(smax / 2)));
    EXPECT_TRUE(q.converged);
    EXPECT_LT(rel(q.value[0], exact), 1e-17L) << "g = " << static_cast<double>(g);
  }

  // Touching equal spheres (rim at the sphere equator for lambda = 1), analytic.
  for (ld lambda : {1.0L, 0.9L, 1e-3L}) {
    const ld r = 1, rb = lambda * r;
    const ld exact = touching_equal_spheres_rolling(r, rb);
    EXPECT_LT(rel(reference_touching_rolling(r, r, lambda), exact), 1e-17L) << "lambda = " << static_cast<double>(lambda);
  }
}

// ---- the log-kernel moments V_k = int_0^1 v^k / (ghat + v) dv, against quadrature ----------------

TEST(StiffnessMoments, MatchQuadratureOnBothSidesOfTheSwitch) {
  for (double ghat : {1e-12, 0.3, 1.0, 1.0000001, 3.0, 1e9}) {
    double V[thmc::detail::bond_series_max_terms + 1];
    thmc::detail::log_kernel_moments(ghat, thmc::detail::bond_series_max_terms, V);
    for (int k : {0, 1, 2, 3, 9, 30, 64}) {
      // v = ghat expm1(s), dv = (ghat + v) ds, flattens the peak at v = 0: the integrand becomes v^k.
      const ld g = ghat, smax = std::log1p(1 / g);
      auto f = [&](ld s) {
        const ld v = std::min(g * std::expm1(s), ld(1));
        return std::array<ld, 1>{std::pow(v, k)};
      };
      const auto q = thmc_test::integrate<1>(f, 0, smax, static_cast<int>(std::ceil(smax / 2)));
      EXPECT_LT(rel(V[k], q.value[0]), 2e-15L) << "ghat = " << ghat << ", k = " << k;
    }
  }
}

// ---- docs/physics.md section 4 table (n = 1/0.9) ------------------------------------------------------

TEST(BondStiffness, MatchesPhysicsTableForEqualSpheres) {
  struct Row {
    double m, normal, normal_unit, rolling, rolling_unit;  // printed value and its last digit
  };
  // The printed 0.1748 at m = 0.01 is the rounding of a truncated 0.17475; the integral is 0.1747457
  // (mpmath quadrature, 40 digits), so rows are checked to 0.6 units of the last printed digit.
  const Row rows[] = {{0.2, 1.938, 1e-3, 0.0937, 1e-4},  {0.1, 2.789, 1e-3, 0.1203, 1e-4},
                      {0.05, 3.767, 1e-3, 0.1428, 1e-4}, {0.01, 6.331, 1e-3, 0.1748, 1e-4},
                      {0.001, 10.27, 1e-2, 0.1887, 1e-4}, {1e-6, 22.31, 1e-2, 0.1914, 1e-4}};
  const double n = 1 / 0.9;
  for (const Row& row : rows) {
    EXPECT_NEAR(thmc::normal_stiffness_factor(n, row.m), row.normal, 0.6 * row.normal_unit) << "m = " << row.m;
    EXPECT_NEAR(thmc::rolling_stiffness_factor(n, row.m), row.rolling, 0.6 * row.rolling_unit) << "m = " << row.m;
    // The same through bond_stiffness in SI units.
    const double w = 2 * 0.9 * kR;
    const auto k = thmc::bond_stiffness(kE, kNu, kR, kR, row.m * w, 0.9, 1e-12);
    EXPECT_NEAR(k.normal / (kE * w), row.normal, 0.6 * row.normal_unit);
    EXPECT_NEAR(k.rolling / (kE * w * w * w), row.rolling, 0.6 * row.rolling_unit);
  }
}

// ---- against the reference quadrature over the domain -------------------------------------------

struct Worst {
  ld normal = 0, rolling = 0;
};

Worst check_against_reference(double ratio, const double* ns, int nn, const double* ms, int nm, ld tol) {
  Worst worst;
  for (int i = 0; i < nn; ++i) {
    for (int j = 0; j < nm; ++j) {
      const double lambda = 1 / ns[i];
      const double r1 = kR, r2 = ratio * kR;
      const double w = 2 * lambda * kR;
      const double gap = ms[j] * w;
      const auto k = thmc::bond_stiffness(kE, kNu, r1, r2, gap, lambda, 1e-300);
      const Reference ref = reference_stiffness(r1, r2, gap, lambda);
      const ld en = rel(k.normal / kE, ref.normal), er = rel(k.rolling / kE, ref.rolling);
      EXPECT_LE(en, tol) << "normal: r2/r1 = " << ratio << ", n = " << ns[i] << ", m = " << ms[j];
      EXPECT_LE(er, tol) << "rolling: r2/r1 = " << ratio << ", n = " << ns[i] << ", m = " << ms[j];
      worst.normal = std::max(worst.normal, en);
      worst.rolling = std::max(worst.rolling, er);
    }
  }
  return worst;
}

TEST(BondStiffness, MatchesQuadratureOverTheDomain) {
  const double ns[] = {1, 1.05, 1.3, 3, 30, 1e3, 1e6};  // n = 1/lambda
  const double ms[] = {1e-8, 1e-5, 1e-2, 0.2, 3, 100};
  Worst all;
  for (double ratio : {1.0, 1.01, 1.5, 3.0, 10.0}) {
    const Worst w = check_against_reference(ratio, ns, 7, ms, 6, 1e-13L);
    all.normal = std::max(all.normal, w.normal);
    all.rolling = std::max(all.rolling, w.rolling);
  }
  std::printf("[ measured ] max relative error vs quadrature: K_nb %.2Le, K_rb %.2Le\n", all.normal, all.rolling);
}

TEST(BondStiffness, MatchesQuadratureAcrossTheThinThickSwitch) {
  // Unequal radii switch from the series (p <= S/4) to the closed form in sigma (p > S/4), and inside
  // the closed form at g = p. For r2/r1 = 3 and lambda = 1, p/S = (4 - sqrt 8)/4 = 0.293: the
  // switch lies at lambda ~ 0.93 (found by bisection on p/S with the cap heights below).
  auto p_over_s = [](double lambda) {
    const double r1 = 1, r2 = 3, rb = lambda;
    return (rb * rb / (r1 + std::sqrt((r1 - rb) * (r1 + rb))) + rb * rb / (r2 + std::sqrt((r2 - rb) * (r2 + rb)))) / 4;
  };
  double lo = 0.5, hi = 1;
  for (int i = 0; i < 60; ++i) (p_over_s((lo + hi) / 2) > 0.25 ? hi : lo) = (lo + hi) / 2;
  for (double lambda : {lo * (1 - 1e-9), hi * (1 + 1e-9), 0.97, 1.0}) {
    const double r1 = kR, r2 = 3 * kR;
    const double rb = lambda * kR;
    const double p = rb * rb / (r1 + std::sqrt((r1 - rb) * (r1 + rb))) + rb * rb / (r2 + std::sqrt((r2 - rb) * (r2 + rb)));
    for (double gap : {p * 0.999999, p * 1.000001, 1e-9 * p, 40 * p}) {
      const auto k = thmc::bond_stiffness(kE, kNu, r1, r2, gap, lambda, 1e-300);
      const Reference ref = reference_stiffness(r1, r2, gap, lambda);
      EXPECT_LE(rel(k.normal / kE, ref.normal), 1e-13L) << "lambda = " << lambda << ", g/p = " << gap / p;
      EXPECT_LE(rel(k.rolling / kE, ref.rolling), 1e-13L) << "lambda = " << lambda << ", g/p = " << gap / p;
    }
  }
}

TEST(BondStiffness, LargeRadiusRatiosStayAccurate) {
  const double ns[] = {1, 2, 1e4};
  const double ms[] = {1e-6, 0.05, 10};
  for (double ratio : {30.0, 1000.0}) check_against_reference(ratio, ns, 3, ms, 3, 1e-13L);
}

// ---- limits and invariants ------------------------------------------------------------------------

TEST(BondStiffness, ThinGapLimits) {
  // K_nb ~ pi E_b R log(1/m) with R = 2 r1 r2 / (r1 + r2) (near rho = 0, h ~ g + rho^2 / R);
  // K_rb tends to the touching-spheres integral, analytic for equal spheres.
  for (double ratio : {1.0, 2.5}) {
    for (double lambda : {1.0, 0.9, 0.01}) {
      const double r1 = kR, r2 = ratio * kR, w = 2 * lambda * kR;
      const double R = 2 * r1 * r2 / (r1 + r2);
      const auto k1 = thmc::bond_stiffness(kE, kNu, r1, r2, 1e-10 * w, lambda, 1e-300);
      const auto k2 = thmc::bond_stiffness(kE, kNu, r1, r2, 1e-11 * w, lambda, 1e-300);
      EXPECT_NEAR((k2.normal - k1.normal) / (kPi * kE * R * std::log(10.0)), 1.0, 1e-7)
          << "r2/r1 = " << ratio << ", lambda = " << lambda;
      ld touching = reference_touching_rolling(r1, r2, lambda);
      if (ratio == 1.0) {
        touching = touching_equal_spheres_rolling(kR, lambda * ld(kR));
      }
      // K_rb(g) falls short of the limit by ~ (g R / R_b^2) log(R_b^2 / (g R)) relative: ~1e-12 here.
      const auto k0 = thmc::bond_stiffness(kE, kNu, r1, r2, 1e-16 * w, lambda, 1e-300);
      EXPECT_LT(rel(k0.rolling / kE, touching), 2e-12L) << "r2/r1 = " << ratio << ", lambda = " << lambda;
      EXPECT_GT(k0.rolling, k1.rolling);  // K_rb rises monotonically towards its finite limit
    }
  }
}

TEST(BondStiffness, SlendernessFloorApplies) {
  const double lambda = 0.9, w = 2 * lambda * kR;
  for (double ratio : {1.0, 2.0}) {
    const auto floor = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, 0.05 * w, lambda, 0.5);
    const auto at_floor = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, 0.5 * w, lambda, 0.5);
    for (double gap : {0.0, -0.3 * kR, 0.2 * w}) {
      const auto k = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, gap, lambda, 0.5);
      EXPECT_EQ(k.normal, floor.normal);
      EXPECT_EQ(k.rolling, floor.rolling);
    }
    EXPECT_DOUBLE_EQ(floor.normal, at_floor.normal);
    const auto above = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, 0.6 * w, lambda, 0.5);
    EXPECT_LT(above.normal, floor.normal);
    // The default floor is m_cri = 0.05.
    const auto by_default = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, -kR * 0.01, lambda);
    const auto explicit_floor = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, 0.05 * w, lambda, 0.05);
    EXPECT_DOUBLE_EQ(by_default.normal, explicit_floor.normal);
    EXPECT_DOUBLE_EQ(by_default.rolling, explicit_floor.rolling);
  }
}

TEST(BondStiffness, SymmetricInTheRadii) {
  for (double ratio : {1.3, 4.0}) {
    for (double lambda : {1.0, 0.5, 1e-3}) {
      for (double m : {1e-4, 0.3}) {
        const double gap = m * 2 * lambda * kR;
        const auto a = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, gap, lambda, 1e-12);
        const auto b = thmc::bond_stiffness(kE, kNu, ratio * kR, kR, gap, lambda, 1e-12);
        EXPECT_DOUBLE_EQ(a.normal, b.normal);
        EXPECT_DOUBLE_EQ(a.rolling, b.rolling);
      }
    }
  }
}

TEST(BondStiffness, EqualSpheresAreTheLimitOfUnequalOnes) {
  // r2 = r1 uses the equal-sphere form, r2 = r1 (1 + 1e-12) the general one: they must agree.
  for (double lambda : {1.0, 0.9, 0.3, 1e-4}) {
    for (double m : {1e-6, 0.05, 20.0}) {
      const double gap = m * 2 * lambda * kR;
      const auto e = thmc::bond_stiffness(kE, kNu, kR, kR, gap, lambda, 1e-12);
      const auto u = thmc::bond_stiffness(kE, kNu, kR, kR * (1 + 1e-12), gap, lambda, 1e-12);
      EXPECT_NEAR(u.normal / e.normal, 1, 1e-11) << "lambda = " << lambda << ", m = " << m;
      EXPECT_NEAR(u.rolling / e.rolling, 1, 1e-11) << "lambda = " << lambda << ", m = " << m;
    }
  }
}

TEST(BondStiffness, ShearAndTwistingFollowPoissonsRatio) {
  for (double nu : {-0.9, 0.0, 0.32, 0.5}) {
    const auto k = thmc::bond_stiffness(kE, nu, kR, 2 * kR, 1e-6, 0.8, 0.05);
    EXPECT_NEAR(k.normal / k.shear, 2 * (1 + nu), 1e-14);
    EXPECT_NEAR(k.rolling / k.twisting, 1 + nu, 1e-14);
    EXPECT_DOUBLE_EQ(thmc::bond_shear_stiffness(k.normal, nu), k.shear);
    EXPECT_DOUBLE_EQ(thmc::bond_twisting_stiffness(k.rolling, nu), k.twisting);
  }
}

// ---- the paper's printed forms and the Gauss-Legendre variant ------------------------------------

TEST(BondStiffness, PrintedFormsAgreeForThickBondsAndCancelForThinOnes) {
  for (double n : {1 / 0.9, 2.0}) {
    for (double m : {1e-4, 0.05, 1.0}) {
      const double ref_n = thmc::normal_stiffness_factor(n, m), ref_r = thmc::rolling_stiffness_factor(n, m);
      EXPECT_NEAR(thmc::normal_stiffness_factor_paper_form(n, m) / ref_n, 1, 1e-12);
      EXPECT_NEAR(thmc::rolling_stiffness_factor_paper_form(n, m) / ref_r, 1, 1e-11);
    }
  }
  // n = 1e4, m = 0.05: the bracket's terms are ~n^2 larger than its value: digits are lost.
  const double n = 1e4, m = 0.05;
  const double err_r = std::fabs(thmc::rolling_stiffness_factor_paper_form(n, m) / thmc::rolling_stiffness_factor(n, m) - 1);
  EXPECT_GT(err_r, 1e-9);
  std::printf("[ measured ] printed rolling bracket at n = 1e4, m = 0.05: relative error %.1e\n", err_r);
}

template <int K>
ld gauss_legendre_error(double ratio, double lambda, double m) {
  const auto rule = thmc::make_gauss_legendre_rule<double, K>();
  const double gap = m * 2 * lambda * kR;
  const auto g = thmc::bond_stiffness_gauss_legendre(rule, kE, kNu, kR, ratio * kR, gap, lambda, 1e-300);
  const Reference ref = reference_stiffness(kR, ratio * kR, gap, lambda);
  return std::max(rel(g.normal / kE, ref.normal), rel(g.rolling / kE, ref.rolling));
}

TEST(BondStiffness, GaussLegendreVariantConverges) {
  const auto rule = thmc::make_gauss_legendre_rule<double, 5>();
  double sum = 0;
  for (double w : rule.weight) sum += w;
  EXPECT_NEAR(sum, 1, 1e-15);
  EXPECT_NEAR(rule.node[2], 0.5, 1e-16);
  EXPECT_NEAR(rule.node[4], 0.5 + 0.5 * std::sqrt(5 + 2 * std::sqrt(10.0 / 7)) / 3, 1e-15);  // x4 of P5
  // The error falls with the node count (lambda = 1: the rim's sqrt singularity slows it down).
  for (double ratio : {1.0, 2.0}) {
    for (double lambda : {1.0, 0.9, 0.05}) {
      for (double m : {1e-6, 0.05}) {
        const ld e4 = gauss_legendre_error<4>(ratio, lambda, m), e8 = gauss_legendre_error<8>(ratio, lambda, m),
                 e16 = gauss_legendre_error<16>(ratio, lambda, m), e32 = gauss_legendre_error<32>(ratio, lambda, m);
        std::printf("[ measured ] GL r2/r1=%g lambda=%g m=%g: k=4 %.1Le  8 %.1Le  16 %.1Le  32 %.1Le\n", ratio, lambda, m,
                    e4, e8, e16, e32);
        EXPECT_LT(e16, e4);
        if (lambda < 1) {
          EXPECT_LT(e32, 1e-12L);
        }
      }
    }
  }
}

// ---- precisions -----------------------------------------------------------------------------------

TEST(BondStiffness, FloatAndLongDoubleAgreeWithDouble) {
  for (double ratio : {1.0, 1.7, 6.0}) {
    for (double lambda : {1.0, 0.6, 0.02}) {
      for (double m : {1e-4, 0.05, 2.0}) {
        const double gap = m * 2 * lambda * kR;
        const auto d = thmc::bond_stiffness(kE, kNu, kR, ratio * kR, gap, lambda, 1e-6);
        const auto f = thmc::bond_stiffness(float(kE), float(kNu), float(kR), float(ratio * kR), float(gap),
                                            float(lambda), 1e-6f);
        EXPECT_NEAR(f.normal / d.normal, 1, 2e-6) << ratio << " " << lambda << " " << m;
        EXPECT_NEAR(f.rolling / d.rolling, 1, 4e-6) << ratio << " " << lambda << " " << m;
        const auto l = thmc::bond_stiffness(ld(kE), ld(kNu), ld(kR), ld(ratio * kR), ld(gap), ld(lambda), 1e-6L);
        EXPECT_NEAR(static_cast<double>(l.normal / d.normal), 1, 2e-15);
        EXPECT_NEAR(static_cast<double>(l.rolling / d.rolling), 1, 6e-15);
      }
    }
  }
}

TEST(BondStiffness, LongDoubleMatchesQuadratureToLongDoublePrecision) {
  ld worst = 0;
  for (ld ratio : {1.0L, 1.5L, 5.0L}) {
    for (ld lambda : {1.0L, 0.7L, 0.2L, 1e-4L}) {
      for (ld m : {1e-7L, 0.05L, 5.0L}) {
        const ld gap = m * 2 * lambda * ld(kR);
        const auto k = thmc::bond_stiffness(ld(kE), ld(kNu), ld(kR), ratio * ld(kR), gap, lambda, 1e-300L);
        const Reference ref = reference_stiffness(ld(kR), ratio * ld(kR), gap, lambda);
        worst = std::max({worst, rel(k.normal / ld(kE), ref.normal), rel(k.rolling / ld(kE), ref.rolling)});
      }
    }
  }
  std::printf("[ measured ] long double: max relative error vs quadrature %.2Le\n", worst);
  EXPECT_LT(worst, 1e-16L);
}

// ---- validation -----------------------------------------------------------------------------------

using thmc_test::expect_invalid;

TEST(BondStiffness, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  auto call = [](double E, double nu, double r1, double r2, double gap, double lambda, double floor) {
    return [=] { (void)thmc::bond_stiffness(E, nu, r1, r2, gap, lambda, floor); };
  };
  for (double bad : {0.0, -1e8, nan, inf}) expect_invalid(call(bad, 0.3, kR, kR, 0, 0.9, 0.05), "E_b");
  for (double bad : {-1.0, -1.5, 0.5000001, nan}) expect_invalid(call(kE, bad, kR, kR, 0, 0.9, 0.05), "nu_b");
  for (double bad : {0.0, -kR, nan}) expect_invalid(call(kE, 0.3, bad, kR, 0, 0.9, 0.05), "r1");
  for (double bad : {0.0, -kR, nan}) expect_invalid(call(kE, 0.3, kR, bad, 0, 0.9, 0.05), "r2");
  for (double bad : {nan, inf}) expect_invalid(call(kE, 0.3, kR, kR, bad, 0.9, 0.05), "gap");
  for (double bad : {0.0, -0.1, 1.0000001, nan}) expect_invalid(call(kE, 0.3, kR, kR, 0, bad, 0.05), "lambda");
  for (double bad : {0.0, -0.05, nan}) expect_invalid(call(kE, 0.3, kR, kR, 0, 0.9, bad), "m_floor");
  const auto rule = thmc::make_gauss_legendre_rule<double, 4>();
  expect_invalid([&] { (void)thmc::bond_stiffness_gauss_legendre(rule, kE, 0.3, kR, kR, 0.0, 0.0, 0.05); }, "lambda");
  expect_invalid([] { (void)thmc::normal_stiffness_factor(0.99, 0.1); }, "n");
  expect_invalid([] { (void)thmc::rolling_stiffness_factor(2.0, 0.0); }, "m");
  expect_invalid([] { (void)thmc::normal_stiffness_factor_paper_form(std::nan(""), 0.1); }, "n");
  expect_invalid([] { (void)thmc::rolling_stiffness_factor_paper_form(2.0, -1.0); }, "m");
  expect_invalid([] { (void)thmc::bond_shear_stiffness(1.0, -1.0); }, "nu_b");
  expect_invalid([] { (void)thmc::bond_twisting_stiffness(-1.0, 0.3); }, "rolling_stiffness");
  // Edges of the domain are accepted.
  EXPECT_NO_THROW((void)thmc::bond_stiffness(kE, 0.5, kR, kR, -kR, 1.0, 1e-9));
  EXPECT_NO_THROW((void)thmc::normal_stiffness_factor(1.0, 1e-9));
}

}  // namespace
