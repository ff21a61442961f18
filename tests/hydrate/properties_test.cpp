// Bond properties from the environment: docs/physics.md 7 rows through the one call, outside the field, size
// effect per bond, invariants over a wide grid, validation.
#include <thmc/hydrate.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "support/expect_invalid.hpp"

namespace {

using thmc::Environment;
using thmc::HydrateOptions;
using thmc::HydrateProperties;
using thmc::Normalisation;
using thmc::TensileSolver;
using thmc::Zone;

using thmc_test::expect_invalid;

constexpr double MPa = 1e6;

static_assert(std::is_trivially_copyable_v<HydrateProperties<double>>);
static_assert(std::is_aggregate_v<HydrateProperties<double>>);
static_assert(std::is_trivially_copyable_v<Environment<float>>);
static_assert(std::is_trivially_copyable_v<HydrateOptions<double>>);
static_assert(std::is_aggregate_v<HydrateOptions<long double>>);

TEST(HydrateProperties, MatchPhysicsTableAt278K10MPa) {
  // docs/physics.md 7, alpha_s = 30: E50, sigma_c, sigma_t (MPa) for eq. 22 as printed and for geometric L.
  const double w[] = {0, 3, 6, 10};
  const double E[] = {356.9, 330.5, 294.1, 229.8}, sc[] = {483.4, 421.6, 336.2, 185.6},
               st[] = {5.725, 5.233, 4.459, 2.778};
  const double sc_geo[] = {51.8, 45.3, 36.3, 20.6}, st_geo[] = {5.416, 4.929, 4.179, 2.611};
  HydrateOptions<double> geometric{}, published{};
  published.normalisation = Normalisation::published;
  EXPECT_EQ(geometric.normalisation, Normalisation::geometric);  // the default reading
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(w[i]);
    const auto p = thmc::hydrate_properties(Environment<double>{278.0, 10 * MPa, w[i]}, published);
    EXPECT_NEAR(p.youngs_modulus / MPa, E[i], 5e-2);
    EXPECT_NEAR(p.compressive_strength / MPa, sc[i], 5e-2);
    EXPECT_NEAR(p.tensile_strength / MPa, st[i], 5e-4);
    EXPECT_EQ(p.zone, Zone::I);
    const auto g = thmc::hydrate_properties(Environment<double>{278.0, 10 * MPa, w[i]}, geometric);
    EXPECT_NEAR(g.compressive_strength / MPa, sc_geo[i], 5e-2);
    EXPECT_NEAR(g.tensile_strength / MPa, st_geo[i], 5e-4);
  }
}

TEST(HydrateProperties, OutsideTheFieldStrengthsAreZeroAndModulusFinite) {
  // P_eq(278 K, 0 wt%) = 4.185 MPa: at 3 MPa the hydrate dissociates.
  for (Normalisation n : {Normalisation::published, Normalisation::exact, Normalisation::geometric}) {
    HydrateOptions<double> o{};
    o.normalisation = n;
    const auto p = thmc::hydrate_properties(Environment<double>{278.0, 3 * MPa, 0.0}, o);
    EXPECT_EQ(p.zone, Zone::III);
    EXPECT_EQ(p.stability_distance, 0.0);
    EXPECT_EQ(p.compressive_strength, 0.0);
    EXPECT_EQ(p.tensile_strength, 0.0);
    EXPECT_EQ(p.youngs_modulus, 150.49e6);  // E50(L = 0), eq. 17
  }
}

TEST(HydrateProperties, WeibullSizeEffectPerBond) {
  const double v_bond = 1.2475e-12;  // lambda = 0.9 bond between touching 0.1 mm spheres [m^3]
  HydrateOptions<double> weibull{};
  weibull.size_effect = thmc::weibull_size_effect(5.0);
  const Environment<double> env{278.0, 10 * MPa, 3.0};
  const auto p = thmc::hydrate_properties(env, weibull, v_bond);
  const auto paper = thmc::hydrate_properties(env);
  // sigma_c is linear in alpha_s; alpha_s = (v_ref/v)^(1/5) by pow.
  const double alpha = std::pow(thmc::reference_cylinder_volume() / v_bond, 0.2);
  EXPECT_NEAR(p.compressive_strength / paper.compressive_strength, alpha / 30, 1e-13);
  EXPECT_EQ(p.youngs_modulus, paper.youngs_modulus);  // eq. 17 has no size effect
  EXPECT_NEAR(p.tensile_strength, thmc::tensile_strength(278.0, 10 * MPa, 3.0, alpha), 1e-6);
}

TEST(HydrateProperties, InvariantsAndSolversOverAWideGrid) {
  // 0 <= sigma_t <= min(sigma_c, max(0, P - P_eq)); E finite >= E50(0); every solver gives the same sigma_t.
  for (Normalisation n : {Normalisation::published, Normalisation::geometric})
    for (double T = 150; T <= 330; T += 12)
      for (double P = 1e3; P <= thmc::domain::max_pressure; P *= 7.3)  // the domain (domain.hpp)
        for (double w : {0.0, 3.0, 10.0, 26.4}) {
          HydrateOptions<double> o{};
          o.normalisation = n;
          const Environment<double> env{T, P, w};
          const auto p = thmc::hydrate_properties(env, o);
          SCOPED_TRACE(::testing::Message() << T << ' ' << P << ' ' << w);
          EXPECT_TRUE(std::isfinite(p.youngs_modulus) && p.youngs_modulus >= 150.49e6);
          EXPECT_GE(p.tensile_strength, 0.0);
          EXPECT_LE(p.tensile_strength, p.compressive_strength * (1 + 1e-12));
          EXPECT_LE(p.tensile_strength, std::fmax(0.0, P - thmc::equilibrium_pressure(T, w)) + 1e-9 * P);
          o.tensile_solver = TensileSolver::brent;
          EXPECT_NEAR(thmc::hydrate_properties(env, o).tensile_strength, p.tensile_strength, 1e-12 * P);
          // The kernel form gives the same result.
          const auto u = thmc::unchecked::hydrate_properties(env, o);
          EXPECT_EQ(u.compressive_strength, p.compressive_strength);
        }
}

TEST(HydrateProperties, FloatAndLongDoubleCompileAndAgree) {
  const auto d = thmc::hydrate_properties(Environment<double>{278.0, 10e6, 6.0});
  const auto f = thmc::hydrate_properties(Environment<float>{278.0f, 10e6f, 6.0f});
  const auto l = thmc::hydrate_properties(Environment<long double>{278.0L, 10e6L, 6.0L});
  EXPECT_NEAR(f.compressive_strength / d.compressive_strength, 1.0, 1e-5);
  EXPECT_NEAR(f.tensile_strength / d.tensile_strength, 1.0, 1e-5);
  EXPECT_NEAR(static_cast<double>(l.tensile_strength) / d.tensile_strength, 1.0, 1e-14);
}

TEST(HydrateProperties, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([] { thmc::hydrate_properties(Environment<double>{0.0, 1e7, 0.0}); }, "temperature T");
  expect_invalid([&] { thmc::hydrate_properties(Environment<double>{nan, 1e7, 0.0}); }, "temperature T");
  expect_invalid([] { thmc::hydrate_properties(Environment<double>{278.0, -1e7, 0.0}); }, "pressure P");
  expect_invalid([] { thmc::hydrate_properties(Environment<double>{278.0, 1e7, 30.0}); }, "salinity w");
  expect_invalid([&] { thmc::hydrate_properties(Environment<double>{278.0, 1e7, nan}); }, "salinity w");
  HydrateOptions<double> o{};
  o.size_effect.alpha = 0;
  expect_invalid([&] { thmc::hydrate_properties(Environment<double>{278.0, 1e7, 0.0}, o); }, "size_effect.alpha");
  o = {};
  o.size_effect = thmc::weibull_size_effect(5.0);
  expect_invalid([&] { thmc::hydrate_properties(Environment<double>{278.0, 1e7, 0.0}, o); }, "bond volume");
  o = {};
  o.normalisation = static_cast<Normalisation>(3);
  expect_invalid([&] { thmc::hydrate_properties(Environment<double>{278.0, 1e7, 0.0}, o); }, "normalisation");
  o = {};
  o.tensile_solver = static_cast<TensileSolver>(-2);
  expect_invalid([&] { thmc::hydrate_properties(Environment<double>{278.0, 1e7, 0.0}, o); }, "tensile solver");
}

}  // namespace
