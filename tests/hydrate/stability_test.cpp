// Stability distance L: docs/physics.md 6/7 reference values, eq. 22 = eq. 21 rounded, zones = bisector of the
// kink, geometric L = brute-force distance to the boundary, continuity, validation.
#include <thmc/hydrate/stability.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "support/expect_invalid.hpp"

namespace {

using thmc::Normalisation;
using thmc::Zone;

using thmc_test::expect_invalid;

constexpr double kT0 = 273.0, kP0 = 2.23e6;

// (x, y) = (T0/T, ln(P/P0)) -> (T, P).
double temperature_of(double x) { return kT0 / x; }
double pressure_of(double y) { return kP0 * std::exp(y); }
// f(w) of eqs. 19/20, as printed in the paper.
double f_of(double w) { return 1 + 0.00253 * (w / 3) + 0.00059 * (w / 3) * (w / 3); }

TEST(Stability, PublishedAndGeometricMatchPhysicsTable) {
  // docs/physics.md 7 at T = 278 K, P = 10 MPa: L (eq. 22 as printed) and the geometric L.
  const double w[] = {0, 3, 6, 10};
  const double published[] = {0.23223, 0.20255, 0.16153, 0.08919};
  const double geometric[] = {0.024878, 0.021759, 0.017461, 0.009895};
  for (int i = 0; i < 4; ++i) {
    const auto p = thmc::stability(278.0, 10e6, w[i], Normalisation::published);
    EXPECT_NEAR(p.distance, published[i], 5e-6) << "w = " << w[i];
    EXPECT_EQ(p.zone, Zone::I);
    EXPECT_NEAR(thmc::stability_distance(278.0, 10e6, w[i], Normalisation::geometric), geometric[i], 5e-7);
    // geometric is the default reading, of every entry point
    EXPECT_EQ(thmc::stability_distance(278.0, 10e6, w[i]),
              thmc::stability_distance(278.0, 10e6, w[i], Normalisation::geometric));
    EXPECT_EQ(thmc::stability(278.0, 10e6, w[i]).distance,
              thmc::stability_distance(278.0, 10e6, w[i], Normalisation::geometric));
    EXPECT_EQ(thmc::unchecked::stability_distance(278.0, 10e6, w[i]),
              thmc::stability_distance(278.0, 10e6, w[i], Normalisation::geometric));
  }
}

// Extracts the coefficients of L = c_x (x - 1) + c_y y - c_r2 r^2 - c_r r - c_0 (r = w/3) in one zone by
// finite differences of the library's L (exact for an affine function, up to rounding).
struct Coefficients {
  double c_x, c_y, c_r2, c_r, c_0;
};
Coefficients extract(Normalisation n, double x1, double x2, double y1, double y2) {
  auto L = [n](double x, double y, double w) {
    return thmc::stability_distance(temperature_of(x), pressure_of(y), w, n);
  };
  Coefficients c{};
  c.c_y = (L(x1, y2, 0) - L(x1, y1, 0)) / (y2 - y1);
  c.c_x = (L(x2, y1, 0) - L(x1, y1, 0)) / (x2 - x1);
  c.c_0 = c.c_x * (x1 - 1) + c.c_y * y1 - L(x1, y1, 0);
  const double d1 = L(x1, y1, 3) - L(x1, y1, 0), d2 = L(x1, y1, 6) - L(x1, y1, 0);  // r = 1, 2
  c.c_r2 = (2 * d1 - d2) / 2;
  c.c_r = -d1 - c.c_r2;
  return c;
}
double round_to(double v, double unit) { return std::round(v / unit) * unit; }

TEST(Stability, PublishedIsExactWithCoefficientsRounded) {
  // Eq. 21, coefficients from first principles: Zone I divides by sqrt(3.5^2 + 1), Zone II by sqrt(7.5^2 + 1).
  const double n1 = std::sqrt(3.5 * 3.5 + 1), n2 = std::sqrt(7.5 * 7.5 + 1);
  const Coefficients exact_i{35 / n1, 1 / n1, 35 * 0.00059 / n1, 35 * 0.00253 / n1, 0};
  const Coefficients exact_ii{7.5 / n2, 1 / n2, 7.5 * 0.00059 / n2, 7.5 * 0.00253 / n2, 0};
  // Zone I: 276-280 K, 10-20 MPa. Zone II: 258-262 K, 2.0-2.2 MPa (below the bisector, above P_eq); all
  // points at 0, 3 and 6 wt% have L > 0 (no clamping).
  const double xi1 = kT0 / 276, xi2 = kT0 / 280, yi1 = std::log(10e6 / kP0), yi2 = std::log(20e6 / kP0);
  const double xii1 = kT0 / 262, xii2 = kT0 / 258, yii1 = std::log(2.0e6 / kP0), yii2 = std::log(2.2e6 / kP0);
  for (int zone = 0; zone < 2; ++zone) {
    const Coefficients& e = zone == 0 ? exact_i : exact_ii;
    const Coefficients x = zone == 0 ? extract(Normalisation::exact, xi1, xi2, yi1, yi2)
                                     : extract(Normalisation::exact, xii1, xii2, yii1, yii2);
    const Coefficients p = zone == 0 ? extract(Normalisation::published, xi1, xi2, yi1, yi2)
                                     : extract(Normalisation::published, xii1, xii2, yii1, yii2);
    SCOPED_TRACE(zone == 0 ? "Zone I" : "Zone II");
    // "exact" is eq. 21 unrounded (finite differences lose ~1e-13 on the small w terms).
    EXPECT_NEAR(x.c_x, e.c_x, 1e-12);
    EXPECT_NEAR(x.c_y, e.c_y, 1e-12);
    EXPECT_NEAR(x.c_r2, e.c_r2, 1e-11);
    EXPECT_NEAR(x.c_r, e.c_r, 1e-11);
    EXPECT_NEAR(x.c_0, 0, 1e-13);
    // "published" carries each exact coefficient rounded to the digits printed in eq. 22.
    const double ux = 1e-3, uy = zone == 0 ? 1e-2 : 1e-3;
    const double ur2 = zone == 0 ? 1e-6 : 1e-7, ur = zone == 0 ? 1e-3 : 1e-6;
    EXPECT_NEAR(p.c_x, round_to(e.c_x, ux), 1e-11);
    EXPECT_NEAR(p.c_y, round_to(e.c_y, uy), 1e-11);
    EXPECT_NEAR(p.c_r2, round_to(e.c_r2, ur2), 1e-11);
    EXPECT_NEAR(p.c_r, round_to(e.c_r, ur), 1e-11);
    EXPECT_NEAR(p.c_0, 0, 1e-13);
  }
}

// Signed distances to the two boundary lines' rays, minimised by golden-section search in long double:
// an independent evaluation of the distance from (x, y) to the boundary polyline of the paper's curve.
long double distance_to_ray(long double px, long double py, long double kx, long double dx, long double dy) {
  // Ray: (kx, 0) + t (dx, dy), t >= 0. Distance^2 is convex in t: golden-section on [0, t_max].
  auto d2 = [&](long double t) {
    const long double ex = kx + t * dx - px, ey = t * dy - py;
    return ex * ex + ey * ey;
  };
  long double a = 0, b = 4 * (std::fabs(px - kx) + std::fabs(py)) / std::sqrt(dx * dx + dy * dy) + 1;
  const long double g = (std::sqrt(5.0L) - 1) / 2;
  long double c = b - g * (b - a), d = a + g * (b - a), fc = d2(c), fd = d2(d);
  for (int i = 0; i < 120; ++i) {
    if (fc < fd) {
      b = d; d = c; fd = fc; c = b - g * (b - a); fc = d2(c);
    } else {
      a = c; c = d; fc = fd; d = a + g * (b - a); fd = d2(d);
    }
  }
  return std::sqrt(std::fmin(std::fmin(fc, fd), std::fmin(d2(0), d2(a + (b - a) / 2))));
}

TEST(Stability, GeometricEqualsBruteForceDistanceToBoundary) {
  std::uint64_t state = 12345;
  auto uniform = [&state] {  // deterministic LCG in [0, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  int tested = 0, zone_ii = 0;
  double worst = 0;
  while (tested < 300) {
    const double w = 26.4 * uniform(), T = 230 + 70 * uniform(), P = 0.5e6 + 40e6 * uniform() * uniform();
    const auto st = thmc::stability(T, P, w, Normalisation::geometric);
    const long double f = f_of(w), x = kT0 / T, y = std::log(P / kP0);
    // Boundary: ray I from the kink (f, 0) towards (-1, 35) (T > T0(w)), ray II towards (1, -7.5).
    const long double dI = distance_to_ray(x, y, f, -1, 35), dII = distance_to_ray(x, y, f, 1, -7.5L);
    const bool inside = y > 35 * (f - x) && y > 7.5L * (f - x);
    if (!inside) {
      EXPECT_EQ(st.zone, Zone::III);
      EXPECT_EQ(st.distance, 0.0);
      continue;
    }
    ++tested;
    const double brute = static_cast<double>(std::fmin(dI, dII));
    EXPECT_NEAR(st.distance, brute, 1e-13) << T << ' ' << P << ' ' << w;
    worst = std::fmax(worst, std::fabs(st.distance - brute));
    if (std::fabs(dI - dII) > 1e-12) {
      EXPECT_EQ(st.zone, dI < dII ? Zone::I : Zone::II);
    }
    zone_ii += st.zone == Zone::II;
  }
  EXPECT_GT(zone_ii, 10);  // both zones were sampled
  RecordProperty("worst_absolute_deviation", ::testing::PrintToString(worst));
}

TEST(Stability, ZoneBoundaryIsTheBisectorOfTheKink) {
  // The interior bisector of the two boundary rays at the kink: the sum of their unit directions.
  const double aI = std::atan2(35.0, -1.0), aII = std::atan2(-7.5, 1.0);
  const double bx = std::cos(aI) + std::cos(aII), by = std::sin(aI) + std::sin(aII);
  const double nb = std::hypot(bx, by), ux = bx / nb, uy = by / nb;  // unit bisector
  EXPECT_NEAR(uy / ux, thmc::unchecked::zone_bisector_slope<double>(), 1e-12);
  for (double w : {0.0, 3.0, 10.0, 26.4})
    for (double t : {1e-3, 0.01, 0.1, 0.3}) {
      const double f = f_of(w), delta = 1e-7 * t;
      // The left normal (-uy, ux) points towards ray I.
      const double xa = f + t * ux - delta * uy, ya = t * uy + delta * ux;
      const double xb = f + t * ux + delta * uy, yb = t * uy - delta * ux;
      EXPECT_EQ(thmc::stability_zone(temperature_of(xa), pressure_of(ya), w), Zone::I) << w << ' ' << t;
      EXPECT_EQ(thmc::stability_zone(temperature_of(xb), pressure_of(yb), w), Zone::II) << w << ' ' << t;
      // On the bisector: the tabulated zone-boundary pressure.
      EXPECT_NEAR(thmc::unchecked::zone_boundary_pressure(temperature_of(f + t * ux), w) / pressure_of(t * uy), 1.0,
                  1e-13);
    }
  // Above the kink temperature the whole field is Zone I.
  for (double P : {4.2e6, 5e6, 1e8}) EXPECT_EQ(thmc::stability_zone(278.0, P, 0.0), Zone::I);
}

TEST(Stability, GeometricIsContinuousAcrossZonesAndAtEquilibrium) {
  for (double w : {0.0, 6.0, 20.0})
    for (double T : {230.0, 250.0, 265.0}) {
      if (T >= thmc::kink_temperature(w)) continue;
      const double Pb = thmc::unchecked::zone_boundary_pressure(T, w);
      for (Normalisation n : {Normalisation::published, Normalisation::exact, Normalisation::geometric}) {
        const auto above = thmc::stability(T, Pb * (1 + 1e-10), w, n);
        const auto below = thmc::stability(T, Pb * (1 - 1e-10), w, n);
        EXPECT_EQ(above.zone, Zone::I);
        EXPECT_EQ(below.zone, Zone::II);
        if (n == Normalisation::geometric) {
          // ln P differs by 2e-10 between the two points; |dL/d ln P| <= 1/sqrt(7.5^2 + 1) = 0.132.
          EXPECT_NEAR(above.distance, below.distance, 2e-10 * 0.14);
        } else if (n == Normalisation::exact) {
          // Eq. 21 jumps by sqrt(35^2 + 1)/sqrt(3.5^2 + 1) there (the true distances are equal).
          EXPECT_NEAR(above.distance / below.distance, std::sqrt(1226 / 13.25), 1e-7);
        }
      }
    }
  // L -> 0 at P_eq (exact and geometric), 0 below.
  for (double w : {0.0, 10.0})
    for (double T : {240.0, 270.0, 278.0, 290.0}) {
      const double Peq = thmc::equilibrium_pressure(T, w);
      for (Normalisation n : {Normalisation::exact, Normalisation::geometric}) {
        EXPECT_LT(thmc::stability_distance(T, Peq * (1 + 1e-9), w, n), 1e-9);
        EXPECT_GT(thmc::stability_distance(T, Peq * (1 + 1e-6), w, n), 0.0);
        EXPECT_EQ(thmc::stability(T, Peq * (1 - 1e-9), w, n).zone, Zone::III);
        EXPECT_EQ(thmc::stability_distance(T, Peq * (1 - 1e-9), w, n), 0.0);
      }
    }
}

TEST(Stability, PublishedIsClampedAtZero) {
  // Eq. 22's rounded coefficients are slightly negative just above P_eq for T > T0: L = 0 there, still Zone I.
  const double Peq = thmc::equilibrium_pressure(278.0, 0.0);
  const auto st = thmc::stability(278.0, Peq * 1.001, 0.0, Normalisation::published);
  EXPECT_EQ(st.zone, Zone::I);
  EXPECT_EQ(st.distance, 0.0);
  EXPECT_GT(thmc::stability_distance(278.0, Peq * 1.001, 0.0, Normalisation::exact), 0.0);
  for (double T = 230; T <= 300; T += 1.7)
    for (double P = 0.3e6; P <= 60e6; P *= 1.21)
      for (double w : {0.0, 3.0, 10.0, 26.4}) EXPECT_GE(thmc::stability_distance(T, P, w), 0.0);
}

TEST(Stability, ZoneThreeIsZeroForAllNormalisations) {
  for (Normalisation n : {Normalisation::published, Normalisation::exact, Normalisation::geometric})
    for (double w : {0.0, 3.0, 26.4})
      for (double T : {250.0, 273.0, 278.0, 300.0}) {
        const auto st = thmc::stability(T, 0.9 * thmc::equilibrium_pressure(T, w), w, n);
        EXPECT_EQ(st.zone, Zone::III);
        EXPECT_EQ(st.distance, 0.0);
      }
}

TEST(Stability, ExtremeInputsAreFinite) {
  for (Normalisation n : {Normalisation::published, Normalisation::exact, Normalisation::geometric})
    for (double w : {0.0, 1e-9, 13.0, 26.0, 26.4}) {
      const double Tk = thmc::kink_temperature(w);
      for (double T : {thmc::domain::min_temperature, 200.0, Tk, 278.0, thmc::domain::max_temperature})
        for (double P : {thmc::domain::min_pressure, thmc::equilibrium_pressure(T, w), kP0, thmc::domain::max_pressure}) {
          if (!(P >= thmc::domain::min_pressure && P <= thmc::domain::max_pressure)) continue;
          const double L = thmc::stability_distance(T, P, w, n);
          EXPECT_TRUE(std::isfinite(L) && L >= 0) << T << ' ' << P << ' ' << w;
        }
    }
}

TEST(Stability, AllRealTypesAgree) {
  const double d = thmc::stability_distance(278.0, 10e6, 3.0);
  EXPECT_NEAR(thmc::stability_distance(278.0f, 10e6f, 3.0f), d, 2e-6);
  EXPECT_NEAR(static_cast<double>(thmc::stability_distance(278.0L, 10e6L, 3.0L)), d, 1e-15);
  EXPECT_EQ(thmc::stability(260.0f, 2e6f, 0.0f, Normalisation::geometric).zone, Zone::II);
}

TEST(Stability, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([] { thmc::stability(0.0, 1e7, 0.0); }, "temperature T");
  expect_invalid([&] { thmc::stability(nan, 1e7, 0.0); }, "temperature T");
  expect_invalid([] { thmc::stability(278.0, -1.0, 0.0); }, "pressure P");
  expect_invalid([&] { thmc::stability_distance(278.0, nan, 0.0); }, "pressure P");
  expect_invalid([] { thmc::stability(278.0, 1e7, -1e-9); }, "salinity w");
  expect_invalid([] { thmc::stability(278.0, 1e7, 26.41); }, "salinity w");
  expect_invalid([] { thmc::stability_zone(278.0, 0.0, 0.0); }, "pressure P");
  expect_invalid([] { thmc::stability(278.0, 1e7, 0.0, static_cast<Normalisation>(7)); }, "normalisation");
}

}  // namespace
