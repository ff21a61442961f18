// The scene's size-effect keys (hydrate.alpha_s, hydrate.size_effect = weibull, hydrate.distance_factor)
// against the library's own functions.
#include <gtest/gtest.h>

#include <cmath>

#include "size_effect.hpp"

namespace {

thmc::HydrateOptions<double> reading(thmc::Normalisation n) {
  thmc::HydrateOptions<double> o{};
  o.normalisation = n;
  return o;
}

TEST(SizeEffectKeys, DefaultsAreTheLibrarysDefaults) {
  dem::Config c;
  const auto o = reading(thmc::Normalisation::geometric);
  const auto mine = dem::scene_hydrate_properties(c, o, 0.0);
  const auto lib = thmc::hydrate_properties(thmc::Environment<double>{c.temperature, c.pore_pressure, c.salinity}, o);
  EXPECT_EQ(mine.compressive_strength, lib.compressive_strength);
  EXPECT_EQ(mine.tensile_strength, lib.tensile_strength);
  EXPECT_EQ(mine.youngs_modulus, lib.youngs_modulus);
  EXPECT_EQ(mine.stability_distance, lib.stability_distance);
}

TEST(SizeEffectKeys, AlphaScalesTheStrengthsAsTheLibraryDoes) {
  dem::Config c;
  c.alpha_s = 60;
  const auto o = reading(thmc::Normalisation::geometric);
  const auto mine = dem::scene_hydrate_properties(c, o, 0.0);
  auto lo = o;
  lo.size_effect = thmc::constant_size_effect(60.0);
  const auto lib = thmc::hydrate_properties(thmc::Environment<double>{c.temperature, c.pore_pressure, c.salinity}, lo);
  EXPECT_EQ(mine.compressive_strength, lib.compressive_strength);
  EXPECT_EQ(mine.tensile_strength, lib.tensile_strength);
  const auto base = dem::scene_hydrate_properties(dem::Config{}, o, 0.0);
  EXPECT_NEAR(mine.compressive_strength / base.compressive_strength, 2.0, 1e-12);
}

// Zone I at the paper's T and P: the geometric reading times sqrt(1226 / 13.25) is the exact reading.
TEST(SizeEffectKeys, DistanceFactorTurnsGeometricIntoExact) {
  for (double w : {0.0, 3.0, 6.0, 10.0}) {
    dem::Config c;
    c.salinity = w;
    c.distance_factor = std::sqrt(1226.0 / 13.25);
    const auto mine = dem::scene_hydrate_properties(c, reading(thmc::Normalisation::geometric), 0.0);
    const auto exact = thmc::hydrate_properties(thmc::Environment<double>{c.temperature, c.pore_pressure, w},
                                                reading(thmc::Normalisation::exact));
    ASSERT_EQ(exact.zone, thmc::Zone::I);
    EXPECT_NEAR(mine.stability_distance / exact.stability_distance, 1, 1e-12) << w;
    EXPECT_NEAR(mine.compressive_strength / exact.compressive_strength, 1, 1e-12) << w;
    EXPECT_NEAR(mine.tensile_strength / exact.tensile_strength, 1, 1e-9) << w;
    EXPECT_NEAR(mine.youngs_modulus / exact.youngs_modulus, 1, 1e-12) << w;
  }
}

TEST(SizeEffectKeys, WeibullPerBondVolume) {
  dem::Config c;
  c.size_effect = "weibull";
  c.weibull_modulus = 5.4647173;
  const auto o = reading(thmc::Normalisation::geometric);
  const double r = 1e-4, lambda = 0.9;
  const double v0 = thmc::size_effect_volume(r, r, 0.0, lambda);
  EXPECT_NEAR(v0, 1.2475016e-12, 1e-18);  // docs/physics.md section 8
  const auto h = dem::scene_hydrate_properties(c, o, v0);
  const auto base = dem::scene_hydrate_properties(dem::Config{}, o, 0.0);  // alpha_s = 30
  EXPECT_NEAR(h.compressive_strength / base.compressive_strength, 1.0, 1e-6);  // m_w chosen for alpha_s = 30 there
  // Half the volume: stronger by 2^(1/m_w).
  const auto half = dem::scene_hydrate_properties(c, o, v0 / 2);
  EXPECT_NEAR(half.compressive_strength / h.compressive_strength, std::pow(2.0, 1 / 5.4647173), 1e-12);
  // A pair overlapping wider than its bond holds no hydrate: 1 % of its g = 0 volume.
  const double deep = thmc::size_effect_volume(r, r, -1.9 * r, lambda);
  EXPECT_NEAR(deep, 0.01 * v0, 1e-20);
}

}  // namespace
