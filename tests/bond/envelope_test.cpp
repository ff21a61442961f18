// Tests of the bond failure envelope (eqs. 5-9, docs/physics.md section 5).
//
// References: the envelope size S in its printed form (eq. 7 radicand) evaluated in long double;
// points generated on the ellipsoid surface from its semi-axes and spherical angles; disk-area
// quadrature (mpmath) for eq. 6; exact dyadic arithmetic; analytic values at the ellipse centre.
#include <thmc/bond/envelope.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "support/expect_invalid.hpp"

namespace {

using thmc::BondResistances;
using thmc::EnvelopeResult;
using thmc::FailureSide;
using thmc::FailureTerm;
namespace uc = thmc::unchecked;

constexpr long double kPi = 3.14159265358979323846264338327950288L;

static_assert(std::is_trivially_copyable_v<BondResistances<double>>);
static_assert(std::is_trivially_copyable_v<EnvelopeResult<double>>);
static_assert(std::is_trivially_copyable_v<EnvelopeResult<float>>);
static_assert(noexcept(uc::is_broken(1.0, 1.0, 1.0, 1.0, BondResistances<double>{1, 1, 1})));
static_assert(noexcept(uc::envelope_check(1.0, 1.0, 1.0, 1.0, BondResistances<double>{1, 1, 1})));

// Eq. 7 radicand exactly as printed: (R_nt + R_nc)^2 - (2 F - R_nc + R_nt)^2, in long double.
long double printed_discriminant(long double tensile, long double compressive, long double force) {
  const long double a = tensile + compressive;
  const long double b = 2 * force - compressive + tensile;
  return a * a - b * b;
}

// Same printed form evaluated in double (what a direct transcription of eq. 7 computes).
double printed_discriminant_double(double tensile, double compressive, double force) {
  const double a = tensile + compressive;
  const double b = 2 * force - compressive + tensile;
  return a * a - b * b;
}

struct Rng {
  std::mt19937_64 engine;
  explicit Rng(unsigned long long seed) : engine(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
};

// Realistic bonds: sigma_t 0.1-10 MPa, sigma_c 1-1000 MPa, R_b 1 um - 1 mm.
BondResistances<double> random_bond(Rng& rng) {
  return thmc::bond_resistances(rng.log_uniform(1e5, 1e7), rng.log_uniform(1e6, 1e9), rng.log_uniform(1e-6, 1e-3));
}

// A unit vector from spherical angles with theta = acos(1 - 2u) (uniform on the sphere).
struct Direction {
  long double x, y, z;
};
Direction random_direction(Rng& rng) {
  const long double theta = std::acos(static_cast<long double>(rng.uniform(-1, 1)));
  const long double phi = 2 * kPi * static_cast<long double>(rng.uniform(0, 1));
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Loads (F_s, M_r, M_t) on the ellipsoid with semi-axes 0.145 sqrt(S), 0.175 R_b sqrt(S),
// 0.189 R_b sqrt(S), scaled by `scale`.
template <class Real>
struct Loads {
  Real shear, rolling, twisting;
};
template <class Real>
Loads<Real> surface_point(long double s, long double bond_radius, const Direction& d, long double scale) {
  const long double root = std::sqrt(s);
  return {static_cast<Real>(std::fabs(0.145L * root * d.x) * scale),
          static_cast<Real>(std::fabs(0.175L * bond_radius * root * d.y) * scale),
          static_cast<Real>(std::fabs(0.189L * bond_radius * root * d.z) * scale)};
}

// ---- eq. 6 --------------------------------------------------------------------------------------

TEST(BondEnvelope, ResistancesAreStrengthTimesDiskArea) {
  // sigma_t = 5.725 MPa, sigma_c = 483.4 MPa (docs/physics.md section 7, w = 0), R_b = 0.9 * 0.1 mm.
  // Reference: mpmath quadrature of the disk area, int_{-Rb}^{Rb} 2 sqrt(Rb^2 - x^2) dx, times sigma.
  const auto r = thmc::bond_resistances(5.725e6, 483.4e6, 9e-5);
  EXPECT_NEAR(r.tensile, 0.145683505328592686950608930291, 2e-16 * 0.1457);
  EXPECT_NEAR(r.compressive, 12.301031698836979016930018673, 2e-16 * 12.3);
  EXPECT_EQ(r.bond_radius, 9e-5);
  // mpmath: 1 MPa over a disk of radius 0.1 mm.
  EXPECT_NEAR(thmc::bond_resistances(1e6, 1e6, 1e-4).tensile, 0.0314159265358979323846264338328, 1e-17);
}

// ---- S: factored form against the printed form ----------------------------------------------------

TEST(BondEnvelope, FactoredDiscriminantMatchesPrintedFormInLongDouble) {
  static_assert(std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits,
                "this test needs a long double wider than double");
  Rng rng(1);
  const double eps = std::numeric_limits<double>::epsilon();
  const long double eps_ld = std::numeric_limits<long double>::epsilon();
  double worst = 0;  // |S - S_ref| / allowance
  int printed_double_fails = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto r = random_bond(rng);
    double f;
    switch (i % 4) {
      case 0: f = rng.uniform(-1.2 * r.tensile, 1.2 * r.compressive); break;
      case 1: f = r.compressive * (1 - std::pow(10.0, -rng.uniform(1, 16))); break;
      case 2: f = -r.tensile * (1 - std::pow(10.0, -rng.uniform(1, 16))); break;
      default: f = std::nextafter(i % 8 == 3 ? r.compressive : -r.tensile, 0.0); break;
    }
    const long double ref = printed_discriminant(r.tensile, r.compressive, f);
    // Long double printed form: absolute error <= ~8 eps_ld (|2F| + R_nc + R_nt)^2; factored double:
    // relative error <= 1.5 eps.
    const long double span = 2 * std::fabs(static_cast<long double>(f)) + r.compressive + r.tensile;
    const long double allowance = 2 * eps * std::fabs(ref) + 16 * eps_ld * span * span;
    const double s = uc::envelope_discriminant(f, r);
    worst = std::max(worst, static_cast<double>(std::fabs(s - ref) / allowance));
    if (std::fabs(printed_discriminant_double(r.tensile, r.compressive, f) - ref) > allowance) ++printed_double_fails;
  }
  EXPECT_LE(worst, 1.0);
  // The printed form in double fails the same bound near the tips: the comparison has teeth.
  EXPECT_GT(printed_double_fails, n / 4);
  std::printf("factored S: worst error / allowance = %.3g; printed double form outside it: %d of %d\n", worst,
              printed_double_fails, n);
}

TEST(BondEnvelope, FactoredDiscriminantIsExactOnDyadicTips) {
  // R_nt = 1, R_nc = 3, F = -1 + 2^-k or 3 - 2^-k: S = 2^(4-k) - 2^(2-2k) exactly (both forms).
  const BondResistances<double> r{1.0, 3.0, 1.0};
  for (int k = 1; k <= 50; ++k) {
    const double exact = std::ldexp(1.0, 4 - k) - std::ldexp(1.0, 2 - 2 * k);
    EXPECT_EQ(uc::envelope_discriminant(-1.0 + std::ldexp(1.0, -k), r), exact) << k;
    EXPECT_EQ(uc::envelope_discriminant(3.0 - std::ldexp(1.0, -k), r), exact) << k;
    if (k <= 30) {  // exact in a 64-bit long double mantissa too
      EXPECT_EQ(printed_discriminant(1.0L, 3.0L, -1.0L + std::ldexp(1.0L, -k)), exact) << k;
    }
  }
}

// ---- eqs. 7-9 -------------------------------------------------------------------------------------

TEST(BondEnvelope, ResistancesPeakAtTheCentreAndMatchPrintedForm) {
  Rng rng(2);
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto r = random_bond(rng);
    // Centre 2 F = R_nc - R_nt: S = (R_nt + R_nc)^2, the maximum.
    const double centre = (r.compressive - r.tensile) / 2;
    const double sum = r.tensile + r.compressive;
    EXPECT_NEAR(uc::shear_resistance(centre, r), 0.145 * sum, 8e-16 * 0.145 * sum);
    EXPECT_NEAR(uc::rolling_resistance(centre, r), 0.175 * r.bond_radius * sum, 1e-15 * 0.175 * r.bond_radius * sum);
    EXPECT_NEAR(uc::twisting_resistance(centre, r), 0.189 * r.bond_radius * sum, 1e-15 * 0.189 * r.bond_radius * sum);
    // Interior point (|2F - (R_nc - R_nt)| <= 0.999 (R_nt + R_nc): printed form well conditioned).
    const double f = centre + 0.4995 * sum * rng.uniform(-1, 1);
    const long double root = std::sqrt(printed_discriminant(r.tensile, r.compressive, f));
    const long double rs = 0.145L * root, rr = 0.175L * r.bond_radius * root, rt = 0.189L * r.bond_radius * root;
    worst = std::max({worst, static_cast<double>(std::fabs(uc::shear_resistance(f, r) - rs) / rs),
                      static_cast<double>(std::fabs(uc::rolling_resistance(f, r) - rr) / rr),
                      static_cast<double>(std::fabs(uc::twisting_resistance(f, r) - rt) / rt)});
    EXPECT_LE(uc::shear_resistance(f, r), uc::shear_resistance(centre, r));
  }
  EXPECT_LE(worst, 4 * std::numeric_limits<double>::epsilon());
  std::printf("resistances vs long double printed form: worst relative error %.3g\n", worst);
}

TEST(BondEnvelope, ResistancesVanishAtAndBeyondTheTipsWithoutNaN) {
  const auto r = thmc::bond_resistances(5.725e6, 483.4e6, 9e-5);
  for (double f : {r.compressive, -r.tensile, std::nextafter(r.compressive, 1e3), std::nextafter(-r.tensile, -1e3),
                   2 * r.compressive, -3 * r.tensile, 1e30, -1e30}) {
    EXPECT_EQ(uc::shear_resistance(f, r), 0.0) << f;
    EXPECT_EQ(uc::rolling_resistance(f, r), 0.0) << f;
    EXPECT_EQ(uc::twisting_resistance(f, r), 0.0) << f;
  }
}

// ---- eq. 5: the ellipsoid -------------------------------------------------------------------------

TEST(BondEnvelope, EllipsoidSurfacePointsHaveUnitUtilisation) {
  Rng rng(3);
  double worst_on = 0, worst_off = 0;
  const long double delta = 1e-9L;
  for (int i = 0; i < 20000; ++i) {
    const auto r = random_bond(rng);
    const double centre = (r.compressive - r.tensile) / 2;
    const double f = centre + 0.4995 * (r.tensile + r.compressive) * rng.uniform(-1, 1);
    const long double s = printed_discriminant(r.tensile, r.compressive, f);
    const Direction d = random_direction(rng);

    const auto on = surface_point<double>(s, r.bond_radius, d, 1.0L);
    const auto e = uc::envelope_check(f, on.shear, on.rolling, on.twisting, r);
    worst_on = std::max(worst_on, std::fabs(e.utilisation - 1.0));

    for (long double scale : {1 - delta, 1 + delta}) {
      const auto p = surface_point<double>(s, r.bond_radius, d, scale);
      const auto q = uc::envelope_check(f, p.shear, p.rolling, p.twisting, r);
      const bool outside = scale > 1;
      worst_off = std::max(worst_off, static_cast<double>(std::fabs(q.utilisation - scale * scale)));
      EXPECT_EQ(q.broken, outside) << i;
      EXPECT_EQ(uc::is_broken(f, p.shear, p.rolling, p.twisting, r), outside) << i;
      EXPECT_EQ(uc::is_broken_squared(f, p.shear * p.shear, p.rolling * p.rolling, p.twisting * p.twisting, r),
                outside)
          << i;
      EXPECT_EQ(q.side, 2 * f > r.compressive - r.tensile ? FailureSide::compression : FailureSide::tension);
    }
  }
  EXPECT_LE(worst_on, 1e-12);
  EXPECT_LE(worst_off, 1e-12);
  std::printf("surface |utilisation - 1|: worst %.3g (on), %.3g (scaled by 1 +- 1e-9)\n", worst_on, worst_off);
}

// Surface points while F_n approaches a tip ulp by ulp. R_nc - F (or R_nt + F) is then exactly k ulps,
// so S = 4 (R_nt + F)(R_nc - F) is known to long double precision: the printed form, equal to it
// (test above), has no digits left there.
void check_tip_approach(const BondResistances<double>& r, bool compression_tip) {
  const double tip = compression_tip ? r.compressive : -r.tensile;
  const double toward_centre = compression_tip ? -1.0 : 1.0;
  const double ulp = std::fabs(tip - std::nextafter(tip, 0.0));
  std::vector<long long> ks;
  for (long long k = 1; k <= 64; ++k) ks.push_back(k);
  for (long long k = 128; k <= (1LL << 40); k *= 2) ks.push_back(k);
  Rng rng(compression_tip ? 4 : 5);
  double worst = 0;
  double previous_resistance = 0;
  const double fixed_shear = 1e-9 * (r.tensile + r.compressive);  // a fixed small load
  bool fixed_broken_closer = false;
  for (long long k : ks) {
    const double f = tip + toward_centre * static_cast<double>(k) * ulp;
    const double gap = compression_tip ? r.compressive - f : r.tensile + f;
    ASSERT_EQ(gap, static_cast<double>(k) * ulp);  // exact (Sterbenz)
    const long double other = compression_tip ? static_cast<long double>(r.tensile) + f
                                              : static_cast<long double>(r.compressive) - f;
    const long double s = 4 * other * gap;
    const Direction d = random_direction(rng);
    const auto p = surface_point<double>(s, r.bond_radius, d, 1.0L);
    const auto e = uc::envelope_check(f, p.shear, p.rolling, p.twisting, r);
    ASSERT_FALSE(std::isnan(e.utilisation)) << k;
    worst = std::max(worst, std::fabs(e.utilisation - 1.0));
    for (long double scale : {1 - 1e-9L, 1 + 1e-9L}) {
      const auto q = surface_point<double>(s, r.bond_radius, d, scale);
      EXPECT_EQ(uc::is_broken(f, q.shear, q.rolling, q.twisting, r), scale > 1) << k;
      EXPECT_EQ(uc::envelope_check(f, q.shear, q.rolling, q.twisting, r).broken, scale > 1) << k;
    }
    const FailureSide side = compression_tip ? FailureSide::compression : FailureSide::tension;
    EXPECT_EQ(e.side, side);
    // Resistance grows strictly away from the tip.
    const double rs = uc::shear_resistance(f, r);
    EXPECT_GT(rs, previous_resistance) << k;
    previous_resistance = rs;
    // A fixed shear load: broken near the tip, intact farther away, never the reverse.
    const auto fixed = uc::envelope_check(f, fixed_shear, 0.0, 0.0, r);
    EXPECT_FALSE(std::isnan(fixed.utilisation));
    EXPECT_EQ(fixed.broken, fixed.utilisation >= 1);
    if (k == 1) fixed_broken_closer = fixed.broken;
    if (fixed.broken) {
      EXPECT_TRUE(fixed_broken_closer) << "broken farther from the tip than closer, k = " << k;
    }
    fixed_broken_closer = fixed.broken;
  }
  EXPECT_LE(worst, 1e-12);
  // At the tip: zero load is critical, hence broken; just beyond: broken by the normal force.
  for (double f : {tip, std::nextafter(tip, tip - toward_centre)}) {
    const auto e = uc::envelope_check(f, 0.0, 0.0, 0.0, r);
    EXPECT_TRUE(e.broken);
    EXPECT_TRUE(uc::is_broken(f, 0.0, 0.0, 0.0, r));
    EXPECT_EQ(e.utilisation, std::numeric_limits<double>::infinity());
    EXPECT_EQ(e.dominant, FailureTerm::normal);
    EXPECT_EQ(e.side, compression_tip ? FailureSide::compression : FailureSide::tension);
  }
}

TEST(BondEnvelope, CompressionTipApproachedInUlps) {
  check_tip_approach(thmc::bond_resistances(5.725e6, 483.4e6, 9e-5), true);
  check_tip_approach(thmc::bond_resistances(2.778e6, 185.6e6, 3.3e-5), true);
}

TEST(BondEnvelope, TensionTipApproachedInUlps) {
  check_tip_approach(thmc::bond_resistances(5.725e6, 483.4e6, 9e-5), false);
  check_tip_approach(thmc::bond_resistances(2.778e6, 185.6e6, 3.3e-5), false);
}

TEST(BondEnvelope, BeyondTheTipsBrokenWithTheSideOfTheNormalForce) {
  const auto r = thmc::bond_resistances(5.725e6, 483.4e6, 9e-5);
  struct Case {
    double force;
    FailureSide side;
  };
  for (const Case c : {Case{r.compressive * (1 + 1e-6), FailureSide::compression},
                       Case{10 * r.compressive, FailureSide::compression}, Case{1e300, FailureSide::compression},
                       Case{-r.tensile * (1 + 1e-6), FailureSide::tension}, Case{-1e3 * r.tensile, FailureSide::tension},
                       Case{-1e300, FailureSide::tension}}) {
    for (double load : {0.0, 1e-3, 1.0}) {
      const auto e = uc::envelope_check(c.force, load, load * 1e-4, load * 1e-4, r);
      EXPECT_TRUE(e.broken) << c.force;
      EXPECT_TRUE(uc::is_broken(c.force, load, load * 1e-4, load * 1e-4, r));
      EXPECT_EQ(e.side, c.side) << c.force;
      EXPECT_EQ(e.dominant, FailureTerm::normal) << c.force;
      EXPECT_EQ(e.utilisation, std::numeric_limits<double>::infinity()) << c.force;
    }
  }
}

TEST(BondEnvelope, SideIsDecidedByTheEllipseCentre) {
  const BondResistances<double> r{1.0, 3.0, 0.5};  // centre F = 1
  EXPECT_EQ(uc::envelope_check(1.0, 0.0, 0.0, 0.0, r).side, FailureSide::tension);  // on the centre: tension
  EXPECT_EQ(uc::envelope_check(std::nextafter(1.0, 2.0), 0.0, 0.0, 0.0, r).side, FailureSide::compression);
  EXPECT_EQ(uc::envelope_check(std::nextafter(1.0, 0.0), 0.0, 0.0, 0.0, r).side, FailureSide::tension);
  // A compressed bond on the tension side of the centre (0 < F < 1) still fails "in tension".
  EXPECT_EQ(uc::envelope_check(0.5, 10.0, 0.0, 0.0, r).side, FailureSide::tension);
}

TEST(BondEnvelope, DominantTermClassification) {
  const auto r = thmc::bond_resistances(5.725e6, 483.4e6, 9e-5);
  const double f = 0.7 * r.compressive;  // right of the centre (~0.494 R_nc): compression side
  // Resistances from the printed form (long double) at this F.
  const long double root = std::sqrt(printed_discriminant(r.tensile, r.compressive, f));
  const double rs = static_cast<double>(0.145L * root), rr = static_cast<double>(0.175L * r.bond_radius * root),
               rt = static_cast<double>(0.189L * r.bond_radius * root);
  struct Case {
    double shear, rolling, twisting;  // fractions of the resistances
    FailureTerm dominant;
    bool broken;
  };
  for (const Case c : {Case{1.01, 0, 0, FailureTerm::shear, true}, Case{0, 1.01, 0, FailureTerm::rolling, true},
                       Case{0, 0, 1.01, FailureTerm::twisting, true}, Case{0.5, 0, 0, FailureTerm::shear, false},
                       Case{0.6, 0.5, 0.4, FailureTerm::shear, false}, Case{0.6, 0.7, 0.4, FailureTerm::rolling, true},
                       Case{0.3, 0.7, 0.8, FailureTerm::twisting, true}, Case{0.1, 0.2, 0.3, FailureTerm::twisting, false},
                       Case{0, 0, 0, FailureTerm::normal, false}}) {
    const auto e = uc::envelope_check(f, c.shear * rs, c.rolling * rr, c.twisting * rt, r);
    const double expected = c.shear * c.shear + c.rolling * c.rolling + c.twisting * c.twisting;
    EXPECT_EQ(e.dominant, c.dominant) << c.shear << ' ' << c.rolling << ' ' << c.twisting;
    EXPECT_EQ(e.broken, c.broken) << c.shear << ' ' << c.rolling << ' ' << c.twisting;
    EXPECT_NEAR(e.utilisation, expected, 1e-14);
    EXPECT_EQ(e.side, FailureSide::compression);
  }
}

TEST(BondEnvelope, IsBrokenAgreesWithEnvelopeCheckAndWithTheDirectCriterion) {
  Rng rng(6);
  int compared = 0;
  for (int i = 0; i < 100000; ++i) {
    auto r = random_bond(rng);
    switch (rng.integer(0, 19)) {  // degenerate bonds now and then
      case 0: r.tensile = 0; break;
      case 1: r.compressive = 0; break;
      case 2: r.tensile = r.compressive = 0; break;
      case 3: r.bond_radius = 0; break;
      default: break;
    }
    const double sum = r.tensile + r.compressive;
    const double f = (r.compressive - r.tensile) / 2 + sum * rng.uniform(-0.6, 0.6);
    // Loads of the order of the resistances at the centre, each exactly zero now and then.
    auto load = [&](double scale) { return rng.integer(0, 4) == 0 ? 0.0 : scale * rng.log_uniform(1e-3, 2.0); };
    const double rb = r.bond_radius > 0 ? r.bond_radius : 9e-5;
    const double fs = load(0.145 * sum), mr = load(0.175 * rb * sum), mt = load(0.189 * rb * sum);
    const auto e = uc::envelope_check(f, fs, mr, mt, r);
    ASSERT_FALSE(std::isnan(e.utilisation)) << i;
    ASSERT_EQ(e.broken, e.utilisation >= 1) << i;
    ASSERT_EQ(uc::is_broken(f, fs, mr, mt, r), e.broken) << i;
    ASSERT_EQ(uc::is_broken_squared(f, fs * fs, mr * mr, mt * mt, r), e.broken) << i;
    const auto esq = uc::envelope_check_squared(f, fs * fs, mr * mr, mt * mt, r);
    ASSERT_EQ(esq.broken, e.broken);
    ASSERT_EQ(esq.dominant, e.dominant);

    // Independent: eq. 5 with divisions, printed S in long double, where it is well defined.
    const long double s = printed_discriminant(r.tensile, r.compressive, f);
    if (s <= 0 || r.bond_radius == 0) {
      ASSERT_TRUE(e.broken) << i;
      continue;
    }
    // Relative error of the reference (printed S in long double) plus a few double roundings.
    const long double span = 2 * std::fabs(static_cast<long double>(f)) + r.compressive + r.tensile;
    const long double tol = 8 * std::numeric_limits<double>::epsilon() +
                            16 * std::numeric_limits<long double>::epsilon() * span * span / s;
    const long double root = std::sqrt(s);
    const long double u = std::pow(fs / (0.145L * root), 2) + std::pow(mr / (0.175L * r.bond_radius * root), 2) +
                          std::pow(mt / (0.189L * r.bond_radius * root), 2);
    ASSERT_NEAR(e.utilisation, static_cast<double>(u), static_cast<double>(tol * u)) << i;
    if (std::fabs(u - 1) > 2 * tol) {
      ASSERT_EQ(e.broken, u > 1) << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 50000);
}

// ---- degenerate bonds -----------------------------------------------------------------------------

TEST(BondEnvelope, ZeroStrengthBondIsBrokenByAnyLoadIncludingNone) {
  const auto r = thmc::bond_resistances(0.0, 0.0, 9e-5);
  EXPECT_EQ(r.tensile, 0.0);
  EXPECT_EQ(r.compressive, 0.0);
  for (double f : {0.0, 1e-12, -1e-12, 1.0}) {
    for (double load : {0.0, 1e-300, 1.0}) {
      const auto e = uc::envelope_check(f, load, load, load, r);
      EXPECT_TRUE(e.broken);
      EXPECT_TRUE(uc::is_broken(f, load, load, load, r));
      EXPECT_EQ(e.utilisation, std::numeric_limits<double>::infinity());
      EXPECT_EQ(e.dominant, FailureTerm::normal);
    }
    EXPECT_EQ(uc::shear_resistance(f, r), 0.0);
    EXPECT_EQ(uc::rolling_resistance(f, r), 0.0);
    EXPECT_EQ(uc::twisting_resistance(f, r), 0.0);
  }
}

TEST(BondEnvelope, ZeroTensileStrengthPutsTheTensionTipAtZeroForce) {
  const auto r = thmc::bond_resistances(0.0, 483.4e6, 9e-5);
  EXPECT_TRUE(uc::is_broken(0.0, 0.0, 0.0, 0.0, r));  // F = 0 is the tension tip
  EXPECT_TRUE(uc::is_broken(-1e-300, 0.0, 0.0, 0.0, r));
  EXPECT_EQ(uc::envelope_check(-1e-300, 0.0, 0.0, 0.0, r).side, FailureSide::tension);
  // Compressed, lightly sheared: intact; utilisation = (F_s / R_s)^2 with S = 4 F R_nc.
  const double f = 1e-3 * r.compressive;
  const double rs = static_cast<double>(0.145L * std::sqrt(printed_discriminant(0.0L, r.compressive, f)));
  const auto e = uc::envelope_check(f, 0.5 * rs, 0.0, 0.0, r);
  EXPECT_FALSE(e.broken);
  EXPECT_NEAR(e.utilisation, 0.25, 1e-14);
}

TEST(BondEnvelope, ZeroBondRadiusGivesZeroMomentResistanceWithoutNaN) {
  const BondResistances<double> r{0.1, 10.0, 0.0};
  EXPECT_EQ(uc::rolling_resistance(1.0, r), 0.0);
  EXPECT_EQ(uc::twisting_resistance(1.0, r), 0.0);
  EXPECT_GT(uc::shear_resistance(1.0, r), 0.0);
  const auto none = uc::envelope_check(1.0, 0.0, 0.0, 0.0, r);  // zero load on zero resistances: broken
  EXPECT_TRUE(none.broken);
  EXPECT_EQ(none.utilisation, std::numeric_limits<double>::infinity());
  const auto rolled = uc::envelope_check(1.0, 0.0, 1e-9, 0.0, r);
  EXPECT_TRUE(rolled.broken);
  EXPECT_EQ(rolled.dominant, FailureTerm::rolling);
  const auto twisted = uc::envelope_check(1.0, 0.0, 1e-12, 1e-9, r);
  EXPECT_EQ(twisted.dominant, FailureTerm::twisting);
  EXPECT_FALSE(std::isnan(twisted.utilisation));
}

TEST(BondEnvelope, NaNLoadInTheKernelCountsAsBroken) {
  const auto r = thmc::bond_resistances(5.725e6, 483.4e6, 9e-5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(uc::is_broken(1.0, nan, 0.0, 0.0, r));
  const auto e = uc::envelope_check(1.0, 0.0, nan, 0.0, r);
  EXPECT_TRUE(e.broken);
  EXPECT_FALSE(std::isnan(e.utilisation));
}

// ---- other real types -----------------------------------------------------------------------------

TEST(BondEnvelope, FloatInstantiation) {
  Rng rng(7);
  float worst = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto rd = random_bond(rng);
    const auto r = thmc::bond_resistances(static_cast<float>(rd.tensile / (kPi * rd.bond_radius * rd.bond_radius)),
                                          static_cast<float>(rd.compressive / (kPi * rd.bond_radius * rd.bond_radius)),
                                          static_cast<float>(rd.bond_radius));
    const float centre = (r.compressive - r.tensile) / 2;
    const float f = centre + 0.4995f * (r.tensile + r.compressive) * static_cast<float>(rng.uniform(-1, 1));
    const long double s = printed_discriminant(r.tensile, r.compressive, f);
    const Direction d = random_direction(rng);
    const auto on = surface_point<float>(s, r.bond_radius, d, 1.0L);
    const auto e = uc::envelope_check(f, on.shear, on.rolling, on.twisting, r);
    worst = std::max(worst, std::fabs(e.utilisation - 1.0f));
    for (long double scale : {1 - 1e-4L, 1 + 1e-4L}) {
      const auto p = surface_point<float>(s, r.bond_radius, d, scale);
      EXPECT_EQ(uc::envelope_check(f, p.shear, p.rolling, p.twisting, r).broken, scale > 1);
      EXPECT_EQ(uc::is_broken(f, p.shear, p.rolling, p.twisting, r), scale > 1);
    }
  }
  EXPECT_LE(worst, 1e-5f);
  std::printf("float surface |utilisation - 1|: worst %.3g\n", static_cast<double>(worst));
  // Tips in float: no NaN, broken at and beyond, intact one ulp inside with no load.
  const auto r = thmc::bond_resistances(5.725e6f, 483.4e6f, 9e-5f);
  for (float tip : {r.compressive, -r.tensile}) {
    EXPECT_TRUE(uc::is_broken(tip, 0.0f, 0.0f, 0.0f, r));
    EXPECT_TRUE(uc::envelope_check(std::nextafter(tip, 2 * tip), 0.0f, 0.0f, 0.0f, r).broken);
    const auto inside = uc::envelope_check(std::nextafter(tip, 0.0f), 0.0f, 0.0f, 0.0f, r);
    EXPECT_FALSE(inside.broken);
    EXPECT_EQ(inside.utilisation, 0.0f);
    EXPECT_GT(uc::shear_resistance(std::nextafter(tip, 0.0f), r), 0.0f);
  }
}

TEST(BondEnvelope, LongDoubleInstantiation) {
  const auto r = thmc::bond_resistances(5.725e6L, 483.4e6L, 9e-5L);
  const long double f = 0.25L * r.compressive;
  const Direction d{0.6L, 0.0L, 0.8L};
  const auto p = surface_point<long double>(printed_discriminant(r.tensile, r.compressive, f), r.bond_radius, d, 1.0L);
  const auto e = thmc::envelope_check(f, p.shear, p.rolling, p.twisting, r);
  EXPECT_NEAR(e.utilisation, 1.0L, 1e-16L);
  EXPECT_EQ(e.dominant, FailureTerm::twisting);  // 0.8^2 > 0.6^2
}

// ---- checked forms --------------------------------------------------------------------------------

using thmc_test::expect_invalid;

TEST(BondEnvelope, CheckedFormsRejectInvalidInputNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto ok = thmc::bond_resistances(5.725e6, 483.4e6, 9e-5);
  expect_invalid([&] { thmc::bond_resistances(-1.0, 1e6, 1e-4); }, "tensile_strength");
  expect_invalid([&] { thmc::bond_resistances(1e6, nan, 1e-4); }, "compressive_strength");
  expect_invalid([&] { thmc::bond_resistances(1e6, 1e6, -1e-4); }, "bond_radius");
  expect_invalid([&] { thmc::bond_resistances(1e6, 1e6, inf); }, "bond_radius");

  expect_invalid([&] { thmc::envelope_check(nan, 0.0, 0.0, 0.0, ok); }, "normal_bond_force");
  expect_invalid([&] { thmc::envelope_check(inf, 0.0, 0.0, 0.0, ok); }, "normal_bond_force");
  expect_invalid([&] { thmc::envelope_check(1.0, nan, 0.0, 0.0, ok); }, "shear_force_magnitude");
  expect_invalid([&] { thmc::envelope_check(1.0, -1.0, 0.0, 0.0, ok); }, "shear_force_magnitude");
  expect_invalid([&] { thmc::envelope_check(1.0, 0.0, nan, 0.0, ok); }, "rolling_moment_magnitude");
  expect_invalid([&] { thmc::envelope_check(1.0, 0.0, 0.0, -1e-9, ok); }, "twisting_moment_magnitude");
  expect_invalid([&] { thmc::is_broken(1.0, 0.0, 0.0, nan, ok); }, "twisting_moment_magnitude");
  expect_invalid([&] { thmc::is_broken(nan, 0.0, 0.0, 0.0, ok); }, "normal_bond_force");
  expect_invalid([&] { thmc::is_broken_squared(1.0, -1.0, 0.0, 0.0, ok); }, "shear_force_squared");
  expect_invalid([&] { thmc::envelope_check_squared(1.0, 0.0, inf, 0.0, ok); }, "rolling_moment_squared");
  expect_invalid([&] { thmc::shear_resistance(nan, ok); }, "normal_bond_force");
  expect_invalid([&] { thmc::rolling_resistance(1.0, BondResistances<double>{-1.0, 1.0, 1e-4}); },
                 "resistances.tensile");
  expect_invalid([&] { thmc::twisting_resistance(1.0, BondResistances<double>{1.0, -1.0, 1e-4}); },
                 "resistances.compressive");
  expect_invalid([&] { thmc::envelope_check(1.0, 0.0, 0.0, 0.0, BondResistances<double>{1.0, 1.0, nan}); },
                 "resistances.bond_radius");
  expect_invalid([&] { thmc::envelope_discriminant(1.0, BondResistances<double>{inf, 1.0, 1e-4}); },
                 "resistances.tensile");

  // Valid input: the checked forms return what the kernels return.
  const auto a = thmc::envelope_check(1.0, 0.01, 1e-7, 2e-7, ok);
  const auto b = uc::envelope_check(1.0, 0.01, 1e-7, 2e-7, ok);
  EXPECT_EQ(a.utilisation, b.utilisation);
  EXPECT_EQ(a.dominant, b.dominant);
  EXPECT_EQ(thmc::is_broken(1.0, 0.01, 1e-7, 2e-7, ok), uc::is_broken(1.0, 0.01, 1e-7, 2e-7, ok));
  EXPECT_EQ(thmc::shear_resistance(1.0, ok), uc::shear_resistance(1.0, ok));
}

}  // namespace
