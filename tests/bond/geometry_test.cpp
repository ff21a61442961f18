// Bond geometry, hydrate volume (eqs. 10-13) and the creation rule, against Monte Carlo values of
// docs/physics.md section 3, a long-double quadrature of the bond region, analytic limits and the
// paper's printed lens formulas evaluated in long double.
#include <thmc/bond/geometry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/expect_invalid.hpp"

namespace {

using LD = long double;
const LD kPi = 3.141592653589793238462643383279502884L;

// ---- independent reference: quadrature of the bond region ----------------------------------------
// At distance rho from the axis, the axial segment between the two centre planes is [0, d]; sphere 1
// (centre 0) covers [-s1, s1], sphere 2 (centre d) covers [d - s2, d + s2], s_i = sqrt(r_i^2 - rho^2).
// The hydrate at rho is the uncovered length of [0, d].
LD uncovered_length(LD r1, LD r2, LD d, LD rho) {
  const LD s1 = rho < r1 ? std::sqrt((r1 - rho) * (r1 + rho)) : 0.0L;
  const LD s2 = rho < r2 ? std::sqrt((r2 - rho) * (r2 + rho)) : 0.0L;
  const LD a_hi = std::fmin(s1, d);         // sphere 1 covers [0, a_hi]
  const LD b_lo = std::fmax(d - s2, 0.0L);  // sphere 2 covers [b_lo, d]
  return std::fmax(0.0L, b_lo - a_hi);      // uncovered: (a_hi, b_lo), empty when they overlap
}

// Tanh-sinh (double exponential) rule on [a, b]: handles the square-root end points (lambda = 1).
template <class F>
LD tanh_sinh(F&& f, LD a, LD b, LD step) {
  const LD half = (b - a) / 2, mid = (a + b) / 2;
  LD sum = 0;
  const int n = static_cast<int>(3.6L / step);
  for (int k = -n; k <= n; ++k) {
    const LD t = k * step;
    const LD y = kPi / 2 * std::sinh(t);
    const LD c = std::cosh(y);
    const LD w = kPi / 2 * std::cosh(t) / (c * c);
    const LD x = std::fmin(b, std::fmax(a, mid + half * std::tanh(y)));
    sum += w * f(x);
  }
  return sum * half * step;
}

// Volume of {rho <= R_b, between the centre planes, outside both spheres} = int 2 pi rho L(rho) drho,
// split where L becomes positive (the rim of the overlap lens, found by bisection).
LD quadrature_volume(LD r1, LD r2, LD gap, LD rb, LD step = 1.0L / 64) {
  const LD d = r1 + r2 + gap;
  auto f = [&](LD rho) { return 2 * kPi * rho * uncovered_length(r1, r2, d, rho); };
  if (!(uncovered_length(r1, r2, d, rb) > 0)) return 0;
  LD lo = 0, hi = rb;
  if (!(uncovered_length(r1, r2, d, 0) > 0)) {
    for (int i = 0; i < 200 && hi - lo > 0; ++i) {
      const LD mid = lo + (hi - lo) / 2;
      if (mid <= lo || mid >= hi) break;
      (uncovered_length(r1, r2, d, mid) > 0 ? hi : lo) = mid;
    }
  } else {
    hi = 0;
  }
  return tanh_sinh(f, hi, rb, step);
}

LD cap_height_direct(LD r, LD rb) { return r - std::sqrt(r * r - rb * rb); }
// Rationalised form, used only to place test points and asymptotes (cap_height is tested above).
LD cap_height_ld(LD r, LD rb) { return rb * rb / (r + std::sqrt((r - rb) * (r + rb))); }

double rel(double value, double reference) { return std::fabs(value - reference) / std::fabs(reference); }

// ---- tests ------------------------------------------------------------------------------------------

TEST(BondGeometry, RadiusWidthAndSlendernessByHand) {
  EXPECT_DOUBLE_EQ(thmc::bond_radius(2e-4, 1e-4, 0.9), 0.9e-4);
  EXPECT_DOUBLE_EQ(thmc::bond_radius(1e-4, 3e-4, 0.5), 0.5e-4);
  EXPECT_DOUBLE_EQ(thmc::bond_width(1e-4, 3e-4, 0.5), 1e-4);
  EXPECT_DOUBLE_EQ(thmc::slenderness(5e-6, 1e-4), 0.05);
  EXPECT_DOUBLE_EQ(thmc::equivalent_diameter(1e-4, 1e-4), 2e-4);
  EXPECT_DOUBLE_EQ(thmc::equivalent_diameter(1e-4, 3e-4), 3e-4);  // 4 * 1 * 3 / (1 + 3) = 3
  EXPECT_DOUBLE_EQ(thmc::diameter_ratio(2e-4, 1.8e-4), 2.0 / 1.8);
}

TEST(BondGeometry, CapHeightAgreesWithLongDoubleAndSeriesWithoutCancellation) {
  for (double ratio : {1.0, 0.999, 0.9, 0.5, 0.1}) {
    const double r = 1e-4, rb = ratio * r;
    const LD ref = cap_height_direct(r, rb);
    EXPECT_LT(rel(thmc::cap_height(r, rb), static_cast<double>(ref)), 4e-16) << ratio;
  }
  EXPECT_DOUBLE_EQ(thmc::cap_height(1e-4, 1e-4), 1e-4);  // R_b = r: hemisphere
  EXPECT_EQ(thmc::cap_height(1e-4, 0.0), 0.0);
  // Thin bond: the direct form cancels completely in double; series h = R^2/(2r) (1 + R^2/(4 r^2) + ...).
  for (double x : {1e-6, 1e-9, 1e-12}) {
    const double r = 2e-4, rb = x * r;
    const double series = rb * rb / (2 * r) * (1 + x * x / 4);
    EXPECT_LT(rel(thmc::cap_height(r, rb), series), 4e-16) << x;
  }
}

TEST(BondGeometry, LensCapsMatchPrintedEq13WithCentreDistance) {
  // eq. 13a,b as printed, d = r1 + r2 + g the centre distance (corrected 13c), in long double.
  for (double r2 : {1.0, 2.0, 7.0, 1000.0})
    for (double g : {-1e-6, -0.01, -0.3, -0.9}) {
      const double r1 = 1.0;
      const LD d = LD(r1) + LD(r2) + LD(g);
      const LD h3 = LD(r2) - (LD(r2) * r2 - LD(r1) * r1 + d * d) / (2 * d);
      const LD h4 = LD(r1) - (LD(r1) * r1 - LD(r2) * r2 + d * d) / (2 * d);
      const double got3 = thmc::lens_cap_height(r2, r1, g), got4 = thmc::lens_cap_height(r1, r2, g);
      // The printed form cancels for small overlaps even in long double: allow its own error.
      const double tol = 8e-16 + 4 * std::numeric_limits<LD>::epsilon() * r2 * r2 / -g;
      EXPECT_LT(rel(got3, static_cast<double>(h3)), tol) << r2 << ' ' << g;
      EXPECT_LT(rel(got4, static_cast<double>(h4)), tol) << r2 << ' ' << g;
      EXPECT_NEAR(got3 + got4, -g, 4e-16 * -g);  // the lens is as thick as the overlap
      // Both caps end on the same circle: r1^2 - (r1 - h4)^2 = r2^2 - (r2 - h3)^2.
      const LD a1 = LD(got4) * (2 * LD(r1) - got4), a2 = LD(got3) * (2 * LD(r2) - got3);
      EXPECT_LT(std::fabs(a1 - a2) / a1, 1e-14L);
    }
  EXPECT_EQ(thmc::lens_cap_height(1.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(thmc::lens_cap_height(1.0, 1.0, 0.3), 0.0);
}

TEST(BondGeometry, AggregateIsConsistentWithTheGeometry) {
  const double r1 = 1e-4, r2 = 2.5e-4, g = -3e-6, lambda = 0.8;
  const auto b = thmc::bond_geometry(r1, r2, g, lambda);
  EXPECT_DOUBLE_EQ(b.bond_radius, 0.8e-4);
  EXPECT_DOUBLE_EQ(b.bond_width, 1.6e-4);
  EXPECT_DOUBLE_EQ(b.centre_distance, r1 + r2 + g);
  EXPECT_DOUBLE_EQ(b.slenderness, g / 1.6e-4);
  EXPECT_DOUBLE_EQ(b.equivalent_diameter, 4 * r1 * r2 / (r1 + r2));
  EXPECT_DOUBLE_EQ(b.diameter_ratio, b.equivalent_diameter / b.bond_width);
  EXPECT_GE(b.diameter_ratio, 1 / lambda);
  EXPECT_NEAR(b.cap_height_1, static_cast<double>(cap_height_direct(r1, 0.8e-4L)), 1e-19);
  EXPECT_NEAR(b.cap_height_2, static_cast<double>(cap_height_direct(r2, 0.8e-4L)), 1e-19);
  EXPECT_NEAR(b.lens_cap_height_1 + b.lens_cap_height_2, -g, 1e-21);
  // Rim height = the geometric axial gap at rho = R_b.
  EXPECT_NEAR(b.rim_height, static_cast<double>(uncovered_length(r1, r2, LD(r1) + r2 + g, 0.8e-4L)), 1e-19);
  const auto open = thmc::bond_geometry(r1, r2, 4e-6, lambda);
  EXPECT_EQ(open.lens_cap_height_1, 0.0);
  EXPECT_EQ(open.lens_cap_height_2, 0.0);
}

TEST(HydrateVolume, MonteCarloValuesOfPhysicsMd) {
  // (r2, R_b, g) -> V with r1 = 1 (docs/physics.md section 3); here min(r1, r2) = 1 so lambda = R_b.
  struct Case { double r2, rb, g, v; };
  const Case cases[] = {{1, 0.9, 0.09, 1.47652}, {1, 0.9, 0, 1.24750},   {1, 0.9, -0.1, 1.00848},
                        {1, 0.9, -0.5, 0.33513}, {2, 0.9, -0.3, 0.30623}, {3, 0.5, -0.05, 0.03435}};
  for (const Case& c : cases) {
    // To the printed 5 decimals (half a unit of the last digit).
    EXPECT_NEAR(thmc::hydrate_volume(1.0, c.r2, c.g, c.rb), c.v, 0.5e-5) << c.r2 << ' ' << c.rb << ' ' << c.g;
    // Scale invariance: r = 1e-4 m gives V * 1e-12 m^3, pair order does not matter.
    const double s = 1e-4;
    EXPECT_LT(rel(thmc::hydrate_volume(c.r2 * s, s, c.g * s, c.rb), thmc::hydrate_volume(1.0, c.r2, c.g, c.rb) * 1e-12),
              1e-14);
  }
}

TEST(HydrateVolume, AgreesWithQuadratureOverRatiosLambdasAndGapCases) {
  for (double ratio : {1.0, 1.7, 4.0, 25.0, 1000.0})
    for (double lambda : {0.01, 0.2, 0.55, 0.9, 1.0}) {
      const double r1 = 1e-4, r2 = ratio * r1, rb = lambda * r1;
      const LD h12 = cap_height_ld(r1, rb) + cap_height_ld(r2, rb);
      for (double g : {0.05 * 2 * rb, 0.0, static_cast<double>(-0.5L * h12), static_cast<double>(-0.97L * h12)}) {
        const double v = thmc::hydrate_volume(r1, r2, g, lambda);
        const LD q = quadrature_volume(r1, r2, g, rb);
        ASSERT_GT(q, 0) << ratio << ' ' << lambda << ' ' << g;
        // Condition number of V in g, h1, h2 near the lens limit (V ~ (g + h1 + h2)^2), and the error of
        // the reference: its integrand d - s1 - s2 loses long-double digits when the gap height is small
        // against d (bound: eps * d * pi R_b^2 / V).
        const double conditioning = 1 + 2 * static_cast<double>((std::fabs(LD(g)) + h12) / (LD(g) + h12));
        const double reference = static_cast<double>(std::numeric_limits<LD>::epsilon() * (LD(r1) + r2) * kPi *
                                                     rb * rb / q);
        EXPECT_LT(rel(v, static_cast<double>(q)), 1e-15 + 4.4e-16 * conditioning + 10 * reference)
            << ratio << ' ' << lambda << ' ' << g;
        // Same formula in long double: double loses no digits beyond the conditioning of the input.
        const LD vl = thmc::hydrate_volume<LD>(r1, r2, g, lambda);
        EXPECT_LT(rel(v, static_cast<double>(vl)), 1e-15 + 4.4e-16 * conditioning) << ratio << ' ' << lambda;
        // The mirrored pair gives the same volume.
        EXPECT_LT(rel(thmc::hydrate_volume(r2, r1, g, lambda), v), 1e-15 + 4.4e-16 * conditioning);
      }
    }
}

TEST(HydrateVolume, MatchesEqs10And12AsPrintedInLongDouble) {
  // eq. 10 / eq. 12 term by term (caps pi h^2 (r - h/3)), eq. 13a,b with d the centre distance,
  // in long double; away from the lens limit, where the printed form does not cancel badly.
  auto cap = [](LD r, LD h) { return kPi * h * h * (r - h / 3); };
  for (double r2 : {1.0, 2.0, 9.0})
    for (double lambda : {0.3, 0.9, 1.0})
      for (double g : {0.07, 0.0, -0.02, -0.2}) {
        const LD r1 = 1, rb = lambda, d = r1 + r2 + g;
        const LD h1 = cap_height_direct(r1, rb), h2 = cap_height_direct(r2, rb);
        if (!(g + h1 + h2 > 0.1L)) continue;
        LD v = kPi * rb * rb * (g + h1 + h2) - cap(r1, h1) - cap(r2, h2);
        if (g < 0) {
          const LD h3 = r2 - (LD(r2) * r2 - r1 * r1 + d * d) / (2 * d);
          const LD h4 = r1 - (r1 * r1 - LD(r2) * r2 + d * d) / (2 * d);
          v += cap(r2, h3) + cap(r1, h4);
        }
        EXPECT_LT(rel(thmc::hydrate_volume(1.0, r2, g, lambda), static_cast<double>(v)), 2e-15)
            << r2 << ' ' << lambda << ' ' << g;
      }
}

TEST(HydrateVolume, QuadratureIsConverged) {
  // The reference itself: halving the step changes nothing at long-double level.
  const LD coarse = quadrature_volume(1, 2, -0.3L, 0.9L, 1.0L / 32), fine = quadrature_volume(1, 2, -0.3L, 0.9L);
  EXPECT_LT(std::fabs(coarse - fine) / fine, 1e-17L);
  const LD c1 = quadrature_volume(1, 1, 0, 1, 1.0L / 32), f1 = quadrature_volume(1, 1, 0, 1);  // lambda = 1
  EXPECT_LT(std::fabs(c1 - f1) / f1, 1e-17L);
}

TEST(HydrateVolume, ContinuousAndSmoothAtZeroGap) {
  // dV/dg = pi R_b^2 on both sides of g = 0 (the lens term is O(g^2)).
  for (double r2 : {1e-4, 3e-4, 0.1})
    for (double lambda : {0.05, 0.9, 1.0}) {
      const double r1 = 1e-4, rb = lambda * r1, eps = 1e-9 * r1;
      const double v0 = thmc::hydrate_volume(r1, r2, 0.0, lambda);
      const double vp = thmc::hydrate_volume(r1, r2, eps, lambda);
      const double vm = thmc::hydrate_volume(r1, r2, -eps, lambda);
      const double slope = kPi * rb * rb;
      EXPECT_LT(rel((vp - v0) / eps, slope), 1e-5) << r2 << ' ' << lambda;
      EXPECT_LT(rel((v0 - vm) / eps, slope), 1e-5) << r2 << ' ' << lambda;
      // Smallest gaps: no jump at all (continuity to rounding).
      const double tiny = 1e-300;
      EXPECT_LT(rel(thmc::hydrate_volume(r1, r2, -tiny, lambda), v0), 2e-15);
      EXPECT_LT(rel(thmc::hydrate_volume(r1, r2, tiny, lambda), v0), 2e-15);
    }
}

TEST(HydrateVolume, VanishesContinuouslyAtTheLensWidthLimit) {
  // Near g* = -(h1 + h2) the volume goes to 0 like pi H^2 / (1/s1 + 1/s2), H = g - g*,
  // s_i = sqrt(r_i^2 - R_b^2) (local linearisation of the gap height at the rim); 0 from g* down.
  for (double r2 : {1e-4, 2e-4, 1e-1})
    for (double lambda : {0.1, 0.6, 0.9}) {
      const double r1 = 1e-4, rb = lambda * r1;
      const LD h12 = cap_height_ld(r1, rb) + cap_height_ld(r2, rb);
      const double gstar = static_cast<double>(-h12);
      EXPECT_EQ(thmc::hydrate_volume(r1, r2, gstar * 1.0000001, lambda), 0.0);
      EXPECT_EQ(thmc::hydrate_volume(r1, r2, -0.9 * (r1 + r2), lambda), 0.0);
      const LD s1 = std::sqrt(LD(r1) * r1 - LD(rb) * rb), s2 = std::sqrt(LD(r2) * r2 - LD(rb) * rb);
      for (double frac : {1e-3, 1e-6}) {
        const double g = static_cast<double>(-h12 * (1 - LD(frac)));
        const LD H = LD(g) + h12;
        const LD asym = kPi * H * H / (1 / s1 + 1 / s2);
        const double v = thmc::hydrate_volume(r1, r2, g, lambda);
        EXPECT_GT(v, 0.0);
        EXPECT_LT(rel(v, static_cast<double>(asym)), 20 * frac) << r2 << ' ' << lambda << ' ' << frac;
      }
      // And against the quadrature close to the limit (the integrand is tiny there: looser).
      const double g = static_cast<double>(-h12 * (1 - 1e-4L));
      const LD q = quadrature_volume(r1, r2, g, rb);
      EXPECT_LT(rel(thmc::hydrate_volume(r1, r2, g, lambda), static_cast<double>(q)), 1e-9) << r2 << ' ' << lambda;
    }
}

TEST(HydrateVolume, MonotoneInGapAndLambda) {
  const double r1 = 1e-4, r2 = 1.6e-4;
  double last = -1;
  for (int i = 0; i <= 400; ++i) {
    const double g = -1.2e-4 + i * 0.5e-6;
    const double v = thmc::hydrate_volume(r1, r2, g, 0.9);
    EXPECT_GE(v, last) << g;
    last = v;
  }
  last = -1;
  for (int i = 1; i <= 100; ++i) {
    const double v = thmc::hydrate_volume(r1, r2, -2e-6, i / 100.0);
    EXPECT_GE(v, last) << i;
    last = v;
  }
}

TEST(HydrateVolume, ThinBondLimitAndExtremes) {
  // lambda -> 0: V -> pi R_b^2 g + pi R_b^4 (1/r1 + 1/r2) / 4 (h_i ~ R_b^2 / (2 r_i)), relative O(lambda^2).
  for (double r2 : {1e-4, 3e-4, 1e-1})
    for (double lambda : {1e-4, 1e-6, 1e-9}) {
      const double r1 = 1e-4, rb = lambda * r1;
      for (double g : {0.0, 0.05 * 2 * rb, 1e-6}) {
        const double limit = kPi * rb * rb * g + kPi * rb * rb * rb * rb / 4 * (1 / r1 + 1 / r2);
        const double v = thmc::hydrate_volume(r1, r2, g, lambda);
        EXPECT_LT(rel(v, limit), 1e-14 + 4 * lambda * lambda) << r2 << ' ' << lambda << ' ' << g;
      }
      EXPECT_EQ(thmc::hydrate_volume(r1, r2, -1e-6, lambda), 0.0);  // lens wider than the thin bond
    }
  // lambda = 1 for equal spheres at contact: exact value 2 pi r^3 (1 - 2/3) = 2 pi r^3 / 3.
  EXPECT_LT(rel(thmc::hydrate_volume(1e-4, 1e-4, 0.0, 1.0), 2 * kPi * 1e-12 / 3), 4e-16);
  // Size ratio 1e3 both ways, finite and positive.
  for (double lambda : {1e-3, 1.0})
    for (double g : {1e-7, -1e-12}) {
      const double v = thmc::hydrate_volume(1e-4, 1e-1, g, lambda);
      EXPECT_TRUE(std::isfinite(v) && v > 0) << lambda << ' ' << g;
      EXPECT_LT(rel(thmc::hydrate_volume(1e-1, 1e-4, g, lambda), v), 4e-15) << lambda << ' ' << g;
    }
}

TEST(HydrateVolume, FloatAndLongDoubleInstantiate) {
  const LD q = quadrature_volume(1, 2, -0.3L, 0.9L);
  const float vf = thmc::hydrate_volume(1.0f, 2.0f, -0.3f, 0.9f);
  const LD vl = thmc::hydrate_volume(1.0L, 2.0L, -0.3L, 0.9L);
  EXPECT_LT(std::fabs(vf - q) / q, 2e-6L);
  EXPECT_LT(std::fabs(vl - q) / q, 1e-17L);
  const auto gf = thmc::bond_geometry(1.0f, 2.0f, -0.3f, 0.9f);
  EXPECT_FLOAT_EQ(gf.bond_radius, 0.9f);
  EXPECT_TRUE(thmc::forms_bond(1.0L, 1.0L, 0.0L, 0.9L, 0.05L));
  static_assert(noexcept(thmc::unchecked::hydrate_volume(1.0, 1.0, 0.0, 0.9)), "kernel must be noexcept");
}

TEST(BondCreation, ThresholdAtCriticalSlenderness) {
  const double r1 = 1e-4, r2 = 2e-4, lambda = 0.9, m_cri = 0.05;
  const double limit = m_cri * 2 * 0.9e-4;  // m_cri w_MH = 9e-6 m
  EXPECT_TRUE(thmc::forms_bond(r1, r2, limit * (1 - 1e-12), lambda, m_cri));
  EXPECT_FALSE(thmc::forms_bond(r1, r2, limit * (1 + 1e-12), lambda, m_cri));
  EXPECT_TRUE(thmc::forms_bond(r1, r2, 0.0, lambda, m_cri));
  EXPECT_FALSE(thmc::forms_bond(r1, r2, 1e-6, lambda, 0.0));
  EXPECT_TRUE(thmc::forms_bond(r1, r2, 0.0, lambda, 0.0));
  // The threshold grows with lambda: a gap of 5e-6 m bonds from lambda = 0.5 on.
  EXPECT_FALSE(thmc::forms_bond(r1, r2, 5e-6, 0.49, m_cri));
  EXPECT_TRUE(thmc::forms_bond(r1, r2, 5e-6, 0.51, m_cri));
  // A deep overlap whose lens is wider than the bond bonds, with zero hydrate volume.
  EXPECT_TRUE(thmc::forms_bond(r1, r2, -5e-6, 0.1, m_cri));
  EXPECT_EQ(thmc::hydrate_volume(r1, r2, -5e-6, 0.1), 0.0);
}

using thmc_test::expect_invalid;

TEST(BondGeometry, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([] { thmc::hydrate_volume(0.0, 1e-4, 0.0, 0.9); }, "r1");
  expect_invalid([] { thmc::hydrate_volume(1e-4, -1e-4, 0.0, 0.9); }, "r2");
  expect_invalid([&] { thmc::hydrate_volume(1e-4, nan, 0.0, 0.9); }, "r2");
  expect_invalid([&] { thmc::hydrate_volume(1e-4, 1e-4, nan, 0.9); }, "gap");
  expect_invalid([] { thmc::hydrate_volume(1e-4, 1e-4, -2e-4, 0.9); }, "gap");  // centre distance 0
  expect_invalid([] { thmc::hydrate_volume(1e-4, 1e-4, 0.0, 0.0); }, "lambda");
  expect_invalid([] { thmc::hydrate_volume(1e-4, 1e-4, 0.0, 1.0000001); }, "lambda");
  expect_invalid([&] { thmc::hydrate_volume(1e-4, 1e-4, 0.0, nan); }, "lambda");
  expect_invalid([] { thmc::forms_bond(1e-4, 1e-4, 0.0, 0.9, -0.01); }, "m_cri");
  expect_invalid([&] { thmc::forms_bond(1e-4, 1e-4, 0.0, 0.9, nan); }, "m_cri");
  expect_invalid([] { thmc::bond_geometry(1e-4, 1e-4, 0.0, -0.5); }, "lambda");
  expect_invalid([] { thmc::bond_radius(-1.0, 1e-4, 0.5); }, "r1");
  expect_invalid([] { thmc::bond_width(1.0, 1e-4, 2.0); }, "lambda");
  expect_invalid([] { thmc::cap_height(1e-4, 2e-4); }, "bond_radius");
  expect_invalid([] { thmc::cap_height(0.0, 0.0); }, "r");
  expect_invalid([] { thmc::lens_cap_height(1e-4, 0.0, -1e-6); }, "r_other");
  expect_invalid([] { thmc::slenderness(1e-6, 0.0); }, "bond_width");
  expect_invalid([&] { thmc::slenderness(nan, 1e-4); }, "gap");
  expect_invalid([] { thmc::diameter_ratio(-1.0, 1e-4); }, "equivalent_diameter");
  expect_invalid([] { thmc::equivalent_diameter(1e-4, 0.0); }, "r2");
}

}  // namespace

// The Weibull volume of a bond (docs/physics.md 8): its hydrate volume, floored at 1 % of the same
// pair's at g = 0 (the reference value there: 1.2475016e-3 mm^3 for 0.1 mm spheres, lambda = 0.9).
TEST(SizeEffectVolume, IsTheHydrateVolumeFlooredAtOnePercentOfTheTouchingPairs) {
  const double r = 1e-4, lambda = 0.9;
  const double v0 = thmc::size_effect_volume(r, r, 0.0, lambda);
  EXPECT_NEAR(v0, 1.2475016e-12, 1e-18);
  for (double gap : {-0.5e-5, 0.0, 5e-6, 9e-6})
    EXPECT_EQ(thmc::size_effect_volume(r, r, gap, lambda), thmc::hydrate_volume(r, r, gap, lambda)) << gap;
  EXPECT_EQ(thmc::hydrate_volume(r, r, -1.9 * r, lambda), 0.0);  // the lens is wider than the bond
  EXPECT_EQ(thmc::size_effect_volume(r, r, -1.9 * r, lambda), 0.01 * v0);
  thmc_test::expect_invalid([] { thmc::size_effect_volume(-1e-4, 1e-4, 0.0, 0.9); }, "r1");
}
