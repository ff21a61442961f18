// Weibull size effect (eq. 24, docs/physics.md 8): reference volume, alpha = 30 for m ~ 5.46, R^(-3/m) scaling,
// SizeEffect, validation.
#include <thmc/hydrate/weibull.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "support/expect_invalid.hpp"

namespace {

using thmc::SizeEffect;
using thmc::SizeEffectKind;

using thmc_test::expect_invalid;

constexpr double mm3 = 1e-9;  // m^3
// Bond volumes of docs/physics.md 3 (Monte Carlo, r1 = r2 = 1, R_b = 0.9) scaled to 0.1 mm spheres:
// g = 0 -> 1.24750, g = 0.09 (= m_cri w_MH) -> 1.47652 (times (0.1 mm)^3).
constexpr double kBondVolumeTouching = 1.24750e-3 * mm3, kBondVolumeGap = 1.47652e-3 * mm3;

TEST(Weibull, ReferenceCylinderVolumeMatchesPhysics) {
  // docs/physics.md 8: 50 mm x 75 mm cylinder = 1.4726e5 mm^3.
  EXPECT_NEAR(thmc::reference_cylinder_volume() / mm3, 1.4726e5, 0.00005e5);
  EXPECT_NEAR(thmc::reference_cylinder_volume<float>() / 1.47262156e-4f, 1.0f, 1e-6f);
}

TEST(Weibull, AlphaThirtyForModulusAboutFivePointFortySix) {
  // docs/physics.md 8: alpha = 30 for m ~= 5.46 with the lambda = 0.9 bond volumes of 0.1 mm spheres.
  const double v_ref = thmc::reference_cylinder_volume();
  EXPECT_NEAR(thmc::weibull_modulus_from_ratio(30.0, v_ref, kBondVolumeTouching), 5.46, 5e-3);
  const double m_gap = thmc::weibull_modulus_from_ratio(30.0, v_ref, kBondVolumeGap);
  EXPECT_GT(m_gap, 5.40);
  EXPECT_LT(m_gap, 5.46);
  // The defining property of eq. 24: ratio^m = v_ref / v (checked with pow in long double).
  for (double m : {3.0, 5.46, 12.0})
    for (double v : {1e-13, kBondVolumeTouching, 1e-6, v_ref, 1.0}) {
      const long double ratio = thmc::weibull_strength_ratio(v_ref, v, m);
      EXPECT_NEAR(static_cast<double>(std::pow(ratio, static_cast<long double>(m)) * v / v_ref), 1.0, 1e-14);
    }
  EXPECT_EQ(thmc::weibull_strength_ratio(v_ref, v_ref, 5.0), 1.0);
}

TEST(Weibull, PerBondAlphaScalesLikeRadiusToMinusThreeOverM) {
  // docs/physics.md 8: with the m that gives 30 at R = 0.1 mm, ~43 at R = 0.05 mm and ~20.5 at 0.2 mm
  // (mpmath, same volumes: 43.8914 and 20.5051).
  const double v_ref = thmc::reference_cylinder_volume();
  const double m = thmc::weibull_modulus_from_ratio(30.0, v_ref, kBondVolumeTouching);
  const auto effect = thmc::weibull_size_effect(m);
  EXPECT_NEAR(effect.alpha_s(kBondVolumeTouching), 30.0, 1e-12);
  EXPECT_NEAR(effect.alpha_s(kBondVolumeTouching / 8), 43.8914, 1e-4);
  EXPECT_NEAR(effect.alpha_s(kBondVolumeTouching * 8), 20.5051, 1e-4);
  for (double scale : {0.3, 0.5, 2.0, 4.0})
    EXPECT_NEAR(effect.alpha_s(kBondVolumeTouching * scale * scale * scale), 30 * std::pow(scale, -3 / m), 1e-11);
}

TEST(Weibull, SizeEffectConstantOrPerBond) {
  const SizeEffect<double> paper{};  // the paper: constant 30
  EXPECT_EQ(paper.kind, SizeEffectKind::constant);
  EXPECT_EQ(paper.alpha_s(kBondVolumeTouching), 30.0);
  EXPECT_EQ(thmc::alpha_s(paper, 0.0), 30.0);  // volume not needed when constant
  EXPECT_EQ(thmc::alpha_s(thmc::constant_size_effect(12.5), 1.0), 12.5);
  const auto weibull = thmc::weibull_size_effect(5.0, 2.0);
  EXPECT_NEAR(thmc::alpha_s(weibull, 2.0 / 32), 2.0, 1e-15);
  EXPECT_NEAR(thmc::unchecked::alpha_s(weibull, 2.0 / 32), 2.0, 1e-15);
  static_assert(std::is_trivially_copyable_v<SizeEffect<double>>);
  static_assert(std::is_aggregate_v<SizeEffect<float>>);
}

TEST(Weibull, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), v = kBondVolumeTouching;
  const double v_ref = thmc::reference_cylinder_volume();
  expect_invalid([&] { thmc::weibull_strength_ratio(-1.0, v, 5.0); }, "reference volume v_ref");
  expect_invalid([&] { thmc::weibull_strength_ratio(v_ref, 0.0, 5.0); }, "volume v");
  expect_invalid([&] { thmc::weibull_strength_ratio(v_ref, v, 0.0); }, "Weibull modulus m");
  expect_invalid([&] { thmc::weibull_strength_ratio(v_ref, v, nan); }, "Weibull modulus m");
  expect_invalid([&] { thmc::weibull_modulus_from_ratio(1.0, v_ref, v); }, "strength ratio");
  expect_invalid([&] { thmc::weibull_modulus_from_ratio(0.5, v_ref, v); }, "strength ratio");  // weaker when smaller
  expect_invalid([&] { thmc::weibull_modulus_from_ratio(-2.0, v_ref, v); }, "strength ratio");
  expect_invalid([&] { thmc::weibull_modulus_from_ratio(30.0, v_ref, v_ref); }, "strength ratio");
  expect_invalid([] { thmc::constant_size_effect(0.0); }, "size_effect.alpha");
  expect_invalid([] { thmc::weibull_size_effect(-5.0); }, "size_effect.weibull_modulus");
  expect_invalid([] { thmc::weibull_size_effect(5.0, 0.0); }, "size_effect.reference_volume");
  expect_invalid([&] { thmc::alpha_s(thmc::weibull_size_effect(5.0), 0.0); }, "bond volume");
  SizeEffect<double> bad{};
  bad.kind = static_cast<SizeEffectKind>(5);
  expect_invalid([&] { thmc::alpha_s(bad, v); }, "size_effect.kind");
}

}  // namespace
