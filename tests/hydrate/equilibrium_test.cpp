// Phase equilibrium: docs/physics.md 6 and 10 reference values, inverse round trips, the Moridis anchor and
// its experimental points, and input validation.
#include <thmc/hydrate/equilibrium.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/expect_invalid.hpp"

namespace {

using thmc::MoridisCurve;
using thmc::PaperCurve;

using thmc_test::expect_invalid;

constexpr double MPa = 1e6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PaperCurve, EquilibriumPressureAt278KMatchesPhysicsTable) {
  // docs/physics.md 6: 4.185, 4.668, 5.426, 7.072 MPa at 0, 3, 6, 10 wt% (printed to 1e-3 MPa).
  const double w[] = {0, 3, 6, 10}, expected[] = {4.185, 4.668, 5.426, 7.072};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(thmc::equilibrium_pressure(278.0, w[i]) / MPa, expected[i], 5e-4) << "w = " << w[i];
}

TEST(PaperCurve, KinkTemperaturesMatchPhysicsTable) {
  // docs/physics.md 6: T0(w) = 273.00, 272.15, 270.99, 268.97 K.
  const double w[] = {0, 3, 6, 10}, expected[] = {273.00, 272.15, 270.99, 268.97};
  for (int i = 0; i < 4; ++i) {
    const double Tk = thmc::kink_temperature(w[i]);
    EXPECT_NEAR(Tk, expected[i], 5e-3) << "w = " << w[i];
    // Both branches meet at P0 there.
    EXPECT_NEAR(thmc::equilibrium_pressure(Tk, w[i]), PaperCurve::reference_pressure, 1e-9 * MPa);
  }
}

TEST(PaperCurve, SalinitySuppressionAt10MPaMatchesPhysicsTable) {
  // docs/physics.md 10: the paper's curve lowers T_eq at 10 MPa by 0.93 / 2.19 / 4.40 K at 3 / 6 / 10 wt%.
  const double pure = thmc::equilibrium_temperature(10 * MPa, 0.0);
  const double w[] = {3, 6, 10}, expected[] = {0.93, 2.19, 4.40};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(pure - thmc::equilibrium_temperature(10 * MPa, w[i]), expected[i], 5e-3) << "w = " << w[i];
}

TEST(PaperCurve, EquilibriumTemperatureInvertsPressure) {
  for (double w : {0.0, 3.0, 10.0, 26.4})
    for (double T = 150; T <= 330; T += 2.5) {
      const double P = thmc::equilibrium_pressure(T, w);
      if (P < thmc::domain::min_pressure || P > thmc::domain::max_pressure) continue;  // outside the domain
      EXPECT_NEAR(thmc::equilibrium_temperature(P, w), T, 4e-14 * T) << "T = " << T << ", w = " << w;
    }
  // Exactly at the kink and in long double.
  EXPECT_NEAR(thmc::equilibrium_temperature(PaperCurve::reference_pressure, 3.0), thmc::kink_temperature(3.0), 1e-12);
  for (long double T = 200; T <= 320; T += 10) {
    const long double P = thmc::equilibrium_pressure(T, 6.0L);
    EXPECT_NEAR(static_cast<double>(thmc::equilibrium_temperature(P, 6.0L) / T), 1.0, 1e-17);
  }
}

// docs/physics.md 10: pure-water experimental points (T K, P MPa).
struct Point {
  double T, P;
};
constexpr Point kExperiment[] = {{190.15, 0.089}, {243.15, 0.983}, {262.4, 1.840},  {278.1, 4.249},
                                 {283.8, 7.579},  {289.4, 14.414}, {294.7, 28.866}, {302.1, 74.291}};

TEST(PaperCurve, WithinThirteenPercentOfExperiment) {
  // docs/physics.md 10: "the paper's bilinear curve is within about +-13%".
  for (const Point& p : kExperiment)
    EXPECT_NEAR(thmc::equilibrium_pressure(p.T, 0.0) / MPa / p.P, 1.0, 0.13) << "T = " << p.T;
}

TEST(MoridisCurve, GivesPhysicsValueAt278K) {
  EXPECT_NEAR(thmc::equilibrium_pressure<MoridisCurve>(278.0, 0.0) / MPa, 4.245, 5e-4);
}

TEST(MoridisCurve, WithinSixPercentOfExperiment) {
  // The documented accuracy of the curve over its validity range [190, 305] K (worst point: 190.15 K, -5.7 %).
  for (const Point& p : kExperiment)
    EXPECT_NEAR(thmc::equilibrium_pressure<MoridisCurve>(p.T, 0.0) / MPa / p.P, 1.0, 0.06) << "T = " << p.T;
}

// The published form, sum a_i T^i with the coefficients of docs/physics.md 10, in long double: checks the
// re-expanded polynomials of the library.
long double moridis_published(long double T) {
  static const long double liquid[] = {-1.94138504464560e5L, 3.31018213397926e3L, -2.25540264493806e1L,
                                       7.67559117787059e-2L, -1.30465829788791e-4L, 8.86065316687571e-8L};
  static const long double ice[] = {-4.38921173434628e1L, 7.76302133739303e-1L, -7.27291427030502e-3L,
                                    3.85413985900724e-5L, -1.03669656828834e-7L, 1.09882180475307e-10L};
  const long double* a = T > 273.5L ? liquid : ice;
  long double sum = 0, power = 1;
  for (int i = 0; i < 6; ++i, power *= T) sum += a[i] * power;
  return sum;
}

TEST(MoridisCurve, ReexpandedPolynomialsEqualPublishedForm) {
  for (double T = 190; T <= 305; T += 0.5) {
    if (T > 271.5 && T <= 275) continue;  // the gap, tested below
    // Published form in long double cancels to ~1e-12 absolute in ln P at 300 K.
    EXPECT_NEAR(MoridisCurve::log_pressure_mpa(T), static_cast<double>(moridis_published(T)), 2e-11) << T;
  }
}

TEST(MoridisCurve, GapBlendIsContinuousAndIncreasing) {
  double previous = MoridisCurve::log_pressure_mpa(270.0);
  for (double T = 270.01; T <= 277; T += 0.01) {
    const double y = MoridisCurve::log_pressure_mpa(T);
    EXPECT_GT(y, previous) << T;
    EXPECT_LT(y - previous, 0.01 * 0.2) << T;  // no jumps: slope stays below 0.2 per K
    previous = y;
  }
  // The crossing of the two published polynomials: 273.4834 K, 2.6573 MPa (found by mpmath.findroot).
  EXPECT_NEAR(thmc::equilibrium_pressure<MoridisCurve>(273.483443449, 0.0) / MPa, 2.6573128, 1e-6);
  EXPECT_NEAR(MoridisCurve::log_pressure_mpa(273.0), static_cast<double>(moridis_published(273.0L)), 1e-11);
  EXPECT_NEAR(MoridisCurve::log_pressure_mpa(274.0), static_cast<double>(moridis_published(274.0L)), 1e-11);
}

TEST(MoridisCurve, EquilibriumTemperatureInvertsPressure) {
  for (double T = 190; T <= 305; T += 0.7) {
    const double P = thmc::equilibrium_pressure<MoridisCurve>(T, 0.0);
    EXPECT_NEAR(thmc::equilibrium_temperature<MoridisCurve>(P, 0.0), T, 1e-10) << T;
  }
  const long double P = thmc::equilibrium_pressure<MoridisCurve>(278.0L, 0.0L);
  EXPECT_NEAR(static_cast<double>(thmc::equilibrium_temperature<MoridisCurve>(P, 0.0L) - 278.0L), 0.0, 1e-13);
}

TEST(Equilibrium, AllRealTypesAgree) {
  const double d = thmc::equilibrium_pressure(278.0, 3.0);
  // float: x - f(w) cancels and 35 (x - f) amplifies: ~40 eps_float relative.
  EXPECT_NEAR(thmc::equilibrium_pressure(278.0f, 3.0f) / d, 1.0, 1e-5);
  EXPECT_NEAR(static_cast<double>(thmc::equilibrium_pressure(278.0L, 3.0L)) / d, 1.0, 1e-15);
  EXPECT_NEAR(thmc::equilibrium_pressure<MoridisCurve>(278.0f, 0.0f) / 4.2448334822e6f, 1.0f, 1e-5f);
  EXPECT_NEAR(thmc::equilibrium_temperature(10e6f, 3.0f), thmc::equilibrium_temperature(10e6, 3.0), 1e-3);
  EXPECT_NEAR(thmc::equilibrium_temperature<MoridisCurve>(1e7f, 0.0f),
              thmc::equilibrium_temperature<MoridisCurve>(1e7, 0.0), 1e-3);
}

// At the ends of the model's domain (thmc/hydrate/domain.hpp) the results are finite.
TEST(Equilibrium, ExtremeInputsAreFinite) {
  for (double w : {0.0, 1e-12, 13.0, 26.0, 26.4})
    for (double T : {thmc::domain::min_temperature, thmc::kink_temperature(w), 400.0, thmc::domain::max_temperature}) {
      const double P = thmc::equilibrium_pressure(T, w);
      EXPECT_TRUE(std::isfinite(P) && P >= 0) << T << ' ' << w;
    }
  EXPECT_TRUE(std::isfinite(thmc::equilibrium_temperature(thmc::domain::min_pressure, 26.4)));
  EXPECT_TRUE(std::isfinite(thmc::equilibrium_temperature(thmc::domain::max_pressure, 0.0)));
  EXPECT_TRUE(std::isfinite(thmc::unchecked::equilibrium_temperature(1e-300, 26.4)));
  EXPECT_EQ(thmc::unchecked::equilibrium_temperature(1e22, 0.0), kInf);  // above P0 exp(35): no T_eq
}

// A temperature or pressure no user can mean is refused, naming the likely unit (domain.hpp).
TEST(Equilibrium, UnitMistakesAreRefusedNamingTheUnit) {
  expect_invalid([] { thmc::equilibrium_pressure(5.0, 3.0); }, "temperature T",
                 "invalid temperature T = 5 K (must be >= 100 K: far colder than any condition of the model; a "
                 "temperature in degrees C or F? 5 C = 41 F = 278.15 K)");
  expect_invalid([] { thmc::equilibrium_pressure(41.0, 3.0); }, "temperature T", "degrees C or F");
  expect_invalid([] { thmc::equilibrium_pressure(700.0, 3.0); }, "temperature T", "critical point of water");
  expect_invalid([] { thmc::equilibrium_temperature(10.0, 3.0); }, "pressure P",
                 "invalid pressure P = 10 Pa (must be >= 1000 Pa: below any hydrate's stability (2.2 MPa at 273 K); "
                 "a pressure in MPa or bar? 10 MPa = 100 bar = 1e7 Pa)");
  expect_invalid([] { thmc::equilibrium_temperature(3e9, 3.0); }, "pressure P", "1 GPa");
}

TEST(Equilibrium, InvalidInputsThrowNamingTheParameter) {
  expect_invalid([] { thmc::equilibrium_pressure(0.0, 0.0); }, "temperature T");
  expect_invalid([] { thmc::equilibrium_pressure(-1.0, 0.0); }, "temperature T");
  expect_invalid([] { thmc::equilibrium_pressure(kNaN, 0.0); }, "temperature T");
  expect_invalid([] { thmc::equilibrium_pressure(278.0, -0.1); }, "salinity w");
  expect_invalid([] { thmc::equilibrium_pressure(278.0, 26.5); }, "salinity w");
  expect_invalid([] { thmc::equilibrium_pressure(278.0, kNaN); }, "salinity w");
  expect_invalid([] { thmc::equilibrium_temperature(0.0, 0.0); }, "pressure P");
  expect_invalid([] { thmc::equilibrium_temperature(kInf, 0.0); }, "pressure P");
  expect_invalid([] { thmc::equilibrium_temperature(1e22, 0.0); }, "pressure P");
  expect_invalid([] { thmc::equilibrium_pressure(99.9, 0.0); }, "temperature T");
  expect_invalid([] { thmc::kink_temperature(30.0); }, "salinity w");
  expect_invalid([] { thmc::salinity_factor(-1.0); }, "salinity w");
  expect_invalid([] { thmc::equilibrium_pressure<MoridisCurve>(278.0, 3.0); }, "salinity w");
  expect_invalid([] { thmc::equilibrium_pressure<MoridisCurve>(150.0, 0.0); }, "temperature T");
  expect_invalid([] { thmc::equilibrium_pressure<MoridisCurve>(320.0, 0.0); }, "temperature T");
  expect_invalid([] { thmc::equilibrium_temperature<MoridisCurve>(1e9, 0.0); }, "pressure P");
  expect_invalid([] { thmc::equilibrium_temperature<MoridisCurve>(4e6, 3.0); }, "salinity w");
}

}  // namespace
