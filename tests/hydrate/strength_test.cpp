// Strength and modulus (eqs. 16, 17, 23): docs/physics.md 7 reference rows, Wright omega against mpmath, the
// four tensile solvers against an independent long-double bisection, zone changes, validation.
#include <thmc/hydrate/strength.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "support/expect_invalid.hpp"

namespace {

using thmc::Normalisation;
using thmc::TensileSolver;
using thmc::Zone;

using thmc_test::expect_invalid;

constexpr double MPa = 1e6;

TEST(Strength, PublishedRowsMatchPhysicsTable) {
  // docs/physics.md 7: T = 278 K, P = 10 MPa, alpha_s = 30, eq. 22 as printed (MPa, to the printed digits).
  struct Row {
    double w, q_max, E50, sigma_c, s, sigma_t;
  };
  const Row rows[] = {{0, 16.112, 356.9, 483.4, 4.2745, 5.725},
                      {3, 14.053, 330.5, 421.6, 4.7669, 5.233},
                      {6, 11.207, 294.1, 336.2, 5.5414, 4.459},
                      {10, 6.188, 229.8, 185.6, 7.2224, 2.778}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.w);
    const double L = thmc::stability_distance(278.0, 10 * MPa, r.w, Normalisation::published);
    EXPECT_NEAR(thmc::peak_deviator_stress(L) / MPa, r.q_max, 5e-4);
    EXPECT_NEAR(thmc::secant_modulus(L) / MPa, r.E50, 5e-2);
    EXPECT_NEAR(thmc::compressive_strength(278.0, 10 * MPa, r.w, 30.0, Normalisation::published) / MPa, r.sigma_c,
                5e-2);
    const auto t = thmc::solve_tensile_strength(278.0, 10 * MPa, r.w, 30.0, Normalisation::published);
    EXPECT_NEAR(t.failure_stress / MPa, r.s, 5e-5);
    EXPECT_NEAR(t.tensile_strength / MPa, r.sigma_t, 5e-4);
    EXPECT_EQ(thmc::tensile_strength(278.0, 10 * MPa, r.w, 30.0, Normalisation::published), t.tensile_strength);
    EXPECT_EQ(t.zone, Zone::I);
  }
}

TEST(Strength, GeometricRowsMatchPhysicsTable) {
  const double w[] = {0, 3, 6, 10}, sigma_c[] = {51.8, 45.3, 36.3, 20.6}, sigma_t[] = {5.416, 4.929, 4.179, 2.611};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(thmc::compressive_strength(278.0, 10 * MPa, w[i], 30.0, Normalisation::geometric) / MPa, sigma_c[i],
                5e-2);
    EXPECT_NEAR(thmc::tensile_strength(278.0, 10 * MPa, w[i], 30.0, Normalisation::geometric) / MPa, sigma_t[i], 5e-4);
    // geometric is the default reading
    EXPECT_EQ(thmc::compressive_strength(278.0, 10 * MPa, w[i], 30.0),
              thmc::compressive_strength(278.0, 10 * MPa, w[i], 30.0, Normalisation::geometric));
    EXPECT_EQ(thmc::tensile_strength(278.0, 10 * MPa, w[i], 30.0),
              thmc::tensile_strength(278.0, 10 * MPa, w[i], 30.0, Normalisation::geometric));
    EXPECT_EQ(thmc::solve_tensile_strength(278.0, 10 * MPa, w[i], 30.0).tensile_strength,
              thmc::tensile_strength(278.0, 10 * MPa, w[i], 30.0, Normalisation::geometric));
  }
}

TEST(WrightOmega, MatchesMpmathLambertW) {
  // omega(xi) = W0(exp(xi)), from mpmath.lambertw(mpmath.exp(xi)) at 50 digits (1e10: Newton on
  // w + ln w = xi in mpmath).
  struct Ref {
    long double xi, omega;
  };
  const Ref refs[] = {{-700, 9.859676543759770856705373e-305L}, {-50, 1.928749847963917783016971e-22L},
                      {-13, 2.260324297909348529112947e-6L},    {-12, 6.144174602330691591849379e-6L},
                      {-5, 0.006693000497730993274410314L},     {-2, 0.120028238987641229484688L},
                      {-1, 0.2784645427610737951093587L},       {-0.5L, 0.4046738485459385205636755L},
                      {0, 0.5671432904097838729999687L},        {0.5L, 0.7662486081617502588774686L},
                      {1, 1},                                   {1.5L, 1.264959720125500541968367L},
                      {2, 1.557145598997611416858672L},         {5, 3.693441358960649804323739L},
                      {20, 17.15756104621555293218341L},        {100, 95.44148664557583184017204L},
                      {1e4L, 9990.790580994251924861813L},      {1e10L, 9999999976.974149072362128L}};
  for (const Ref& r : refs) {
    const auto d = thmc::unchecked::wright_omega_solve(static_cast<double>(r.xi));
    EXPECT_TRUE(d.converged);
    EXPECT_LE(d.iterations, 3) << static_cast<double>(r.xi);
    EXPECT_NEAR(d.value / static_cast<double>(r.omega), 1.0, 4 * std::numeric_limits<double>::epsilon())
        << static_cast<double>(r.xi);
    const long double l = thmc::unchecked::wright_omega(r.xi);
    EXPECT_NEAR(static_cast<double>(l / r.omega - 1), 0.0, 8 * std::numeric_limits<long double>::epsilon())
        << static_cast<double>(r.xi);
    if (r.xi > -80 && r.xi < 80) {
      EXPECT_NEAR(thmc::unchecked::wright_omega(static_cast<float>(r.xi)) / static_cast<float>(r.omega), 1.0f, 4e-7f);
    }
  }
  EXPECT_EQ(thmc::wright_omega(1e300), 1e300);
  expect_invalid([] { thmc::wright_omega(std::numeric_limits<double>::quiet_NaN()); }, "xi");
}

// The generalised root of eq. 23, sup{s in (P_eq, P) : P - s - alpha 69.38 MPa L(T, s, w) > 0}, by plain
// bisection in long double: the independent reference for all four library solvers.
long double reference_failure_stress(long double T, long double P, long double w, long double alpha,
                                     Normalisation n) {
  auto g = [&](long double s) { return P - s - alpha * 69.38e6L * thmc::unchecked::stability_distance(T, s, w, n); };
  long double lo = thmc::unchecked::equilibrium_pressure(T, w) * (1 - 1e-15L), hi = P;
  for (int i = 0; i < 200 && hi - lo > 1e-19L * hi; ++i) {
    const long double mid = lo + (hi - lo) / 2;
    (g(mid) > 0 ? lo : hi) = mid;
  }
  return lo + (hi - lo) / 2;
}

TEST(TensileStrength, AllSolversAgreeWithIndependentBisection) {
  const TensileSolver solvers[] = {TensileSolver::closed_form, TensileSolver::newton, TensileSolver::bisection,
                                   TensileSolver::brent};
  double worst_s = 0, worst_sigma = 0;
  int cases = 0, zone_ii = 0, zone_changes = 0;
  for (Normalisation n : {Normalisation::published, Normalisation::exact, Normalisation::geometric})
    for (double T : {240.0, 262.0, 268.0, 271.0, 273.0, 278.0, 285.0, 295.0})
      for (double P : {1.3e6, 2.0e6, 2.5e6, 4e6, 10e6, 30e6, 100e6, 1e9})
        for (double w : {0.0, 3.0, 10.0, 26.4})
          for (double alpha : {0.5, 30.0, 1000.0}) {
            const auto top = thmc::stability(T, P, w, n);
            if (top.distance == 0) continue;
            ++cases;
            const double ref = static_cast<double>(reference_failure_stress(T, P, w, alpha, n));
            for (TensileSolver solver : solvers) {
              const auto r = thmc::solve_tensile_strength(T, P, w, alpha, n, solver);
              SCOPED_TRACE(::testing::Message() << "T " << T << " P " << P << " w " << w << " alpha " << alpha
                                                << " norm " << static_cast<int>(n) << " solver "
                                                << static_cast<int>(solver));
              EXPECT_EQ(r.status, thmc::math::RootStatus::converged);
              EXPECT_NEAR(r.failure_stress / ref, 1.0, 1e-12);
              // sigma_t = P - s: relative to sigma_t the same absolute error, amplified by P/sigma_t.
              const double sigma_ref = P - ref;
              EXPECT_NEAR(r.tensile_strength, sigma_ref, 1e-12 * std::fmax(sigma_ref, 1e-3 * P));
              worst_s = std::fmax(worst_s, std::fabs(r.failure_stress / ref - 1));
              worst_sigma = std::fmax(worst_sigma, std::fabs(r.tensile_strength / sigma_ref - 1));
              EXPECT_GT(r.tensile_strength, 0.0);
              EXPECT_LE(r.tensile_strength, alpha * 69.38e6 * top.distance * (1 + 1e-12));  // L(s) <= L(P)
            }
            const auto c = thmc::solve_tensile_strength(T, P, w, alpha, n);
            zone_ii += c.zone == Zone::II;
            zone_changes += c.zone != top.zone;
          }
  EXPECT_GT(cases, 500);
  EXPECT_GT(zone_ii, 20);
  EXPECT_GT(zone_changes, 20);
  std::ostringstream os;
  os << "worst relative deviation from the reference: s " << worst_s << ", sigma_t " << worst_sigma;
  RecordProperty("accuracy", os.str());
}

TEST(TensileStrength, ClosedFormSolvesTheEquation) {
  // Where the residual is continuous at the root, P - s equals alpha q_max(L(T, s, w)) at the returned s.
  for (Normalisation n : {Normalisation::exact, Normalisation::geometric})
    for (double T : {250.0, 268.0, 278.0, 290.0})
      for (double P : {2.5e6, 10e6, 50e6})
        for (double w : {0.0, 6.0}) {
          if (thmc::stability_distance(T, P, w, n) == 0) continue;
          const auto r = thmc::solve_tensile_strength(T, P, w, 30.0, n);
          const double L_s = thmc::stability_distance(T, r.failure_stress, w, n);
          const double strength = 30.0 * thmc::peak_deviator_stress(L_s);
          if (r.failure_stress == thmc::unchecked::zone_boundary_pressure(T, w)) continue;  // jump root
          EXPECT_NEAR(r.tensile_strength, strength, 1e-12 * P) << T << ' ' << P << ' ' << w;
          EXPECT_GT(r.failure_stress, thmc::equilibrium_pressure(T, w));
          EXPECT_LT(r.failure_stress, P);
        }
}

TEST(TensileStrength, HandlesZoneChangesAndJumps) {
  const double T = 268.0, w = 0.0;  // below the kink: Zone II lies between P_eq and the bisector
  const double Pb = thmc::unchecked::zone_boundary_pressure(T, w), Peq = thmc::equilibrium_pressure(T, w);
  // P in Zone I, s in Zone II; geometric L is continuous there, so the root is a true zero.
  const auto g = thmc::solve_tensile_strength(T, 10e6, w, 30.0, Normalisation::geometric);
  EXPECT_EQ(thmc::stability_zone(T, 10e6, w), Zone::I);
  EXPECT_EQ(g.zone, Zone::II);
  EXPECT_GT(g.failure_stress, Peq);
  EXPECT_LT(g.failure_stress, Pb);
  // Published L jumps ~9.6x up across the bisector: at 100 MPa the residual changes sign there.
  for (Normalisation n : {Normalisation::published, Normalisation::exact}) {
    const auto j = thmc::solve_tensile_strength(T, 100e6, w, 30.0, n);
    EXPECT_NEAR(j.failure_stress / Pb, 1.0, 1e-14);
    EXPECT_EQ(j.zone, Zone::I);
    double d;
    EXPECT_LT(thmc::unchecked::tensile_residual(T, 100e6, w, 30.0, n, Pb * (1 + 1e-12), d), 0.0);
    EXPECT_GT(thmc::unchecked::tensile_residual(T, 100e6, w, 30.0, n, Pb * (1 - 1e-12), d), 0.0);
  }
  // Published L is ~4e-4 (not 0) just above P_eq at 270 K, 10 wt%: for P close to P_eq, s = P_eq.
  const double Peq10 = thmc::equilibrium_pressure(270.0, 10.0);
  const auto e = thmc::solve_tensile_strength(270.0, 3e6, 10.0, 30.0, Normalisation::published);
  EXPECT_NEAR(e.failure_stress / Peq10, 1.0, 1e-14);
  EXPECT_NEAR(e.tensile_strength, 3e6 - Peq10, 1e-6);
  EXPECT_GT(thmc::stability_distance(270.0, Peq10 * (1 + 1e-12), 10.0, Normalisation::published), 3e-4);
}

TEST(TensileStrength, OutsideTheFieldIsZero) {
  for (Normalisation n : {Normalisation::published, Normalisation::exact, Normalisation::geometric})
    for (TensileSolver solver : {TensileSolver::closed_form, TensileSolver::newton, TensileSolver::bisection,
                                 TensileSolver::brent})
      for (double T : {250.0, 278.0, 300.0}) {
        const double Peq = thmc::equilibrium_pressure(T, 3.0);
        for (double P : {0.5 * Peq, Peq}) {
          const auto r = thmc::solve_tensile_strength(T, P, 3.0, 30.0, n, solver);
          EXPECT_EQ(r.tensile_strength, 0.0);
          EXPECT_EQ(r.zone, Zone::III);
          EXPECT_EQ(thmc::compressive_strength(T, 0.5 * Peq, 3.0, 30.0, n), 0.0);
          EXPECT_TRUE(std::isfinite(thmc::compressive_strength(T, Peq, 3.0, 30.0, n)));
        }
      }
  // Eq. 17 keeps E50 = 150.49 MPa at L = 0.
  EXPECT_EQ(thmc::secant_modulus(0.0), 150.49e6);
}

TEST(TensileStrength, ExtremeInputsAreFinite) {
  for (Normalisation n : {Normalisation::published, Normalisation::geometric})
    for (double w : {0.0, 26.4})
      for (double T : {thmc::domain::min_temperature, thmc::kink_temperature(w), 278.0, 320.0})
        for (double P : {thmc::equilibrium_pressure(T, w), 1e8, thmc::domain::max_pressure})
          for (double alpha : {1e-3, 30.0, 1e4}) {
            if (!(P >= thmc::domain::min_pressure && P <= thmc::domain::max_pressure)) continue;  // (P_eq at 100 K, 320 K)
            const auto r = thmc::solve_tensile_strength(T, P, w, alpha, n);
            EXPECT_TRUE(std::isfinite(r.tensile_strength) && r.tensile_strength >= 0) << T << ' ' << P;
            EXPECT_TRUE(std::isfinite(thmc::compressive_strength(T, P, w, alpha, n)));
            const auto b = thmc::solve_tensile_strength(T, P, w, alpha, n, TensileSolver::brent);
            EXPECT_NEAR(r.failure_stress, b.failure_stress, 1e-12 * P) << T << ' ' << P << ' ' << alpha;
          }
}

TEST(Strength, AllRealTypesAgree) {
  const auto published = Normalisation::published;
  const double d = thmc::tensile_strength(278.0, 10e6, 3.0, 30.0, published);
  EXPECT_NEAR(thmc::tensile_strength(278.0f, 10e6f, 3.0f, 30.0f, published) / d, 1.0, 1e-5);
  EXPECT_NEAR(static_cast<double>(thmc::tensile_strength(278.0L, 10e6L, 3.0L, 30.0L, published)) / d, 1.0, 1e-14);
  for (TensileSolver solver : {TensileSolver::newton, TensileSolver::bisection, TensileSolver::brent}) {
    EXPECT_NEAR(thmc::solve_tensile_strength(278.0f, 10e6f, 3.0f, 30.0f, Normalisation::published, solver)
                        .tensile_strength / d, 1.0, 1e-5);
  }
  EXPECT_NEAR(thmc::compressive_strength(278.0f, 10e6f, 3.0f, 30.0f, published) / 421.5936e6f, 1.0f, 1e-5f);
}

TEST(Strength, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([] { thmc::peak_deviator_stress(-0.1); }, "stability distance L");
  expect_invalid([&] { thmc::secant_modulus(nan); }, "stability distance L");
  expect_invalid([] { thmc::compressive_strength(278.0, 1e7, 0.0, 0.0); }, "alpha_s");
  expect_invalid([] { thmc::compressive_strength(278.0, 1e7, 0.0, -30.0); }, "alpha_s");
  expect_invalid([&] { thmc::tensile_strength(278.0, 1e7, 0.0, nan); }, "alpha_s");
  expect_invalid([] { thmc::tensile_strength(-278.0, 1e7, 0.0, 30.0); }, "temperature T");
  expect_invalid([] { thmc::tensile_strength(278.0, 0.0, 0.0, 30.0); }, "pressure P");
  expect_invalid([] { thmc::tensile_strength(278.0, 1e7, 27.0, 30.0); }, "salinity w");
  expect_invalid([] { thmc::solve_tensile_strength(278.0, 1e7, 0.0, 30.0, static_cast<Normalisation>(-1)); },
                 "normalisation");
  expect_invalid([] {
    thmc::solve_tensile_strength(278.0, 1e7, 0.0, 30.0, Normalisation::published, static_cast<TensileSolver>(9));
  }, "tensile solver");
}

}  // namespace
