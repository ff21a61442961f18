// Degenerate frames: coincident centres and a normal reversed within one step give the defined,
// finite results docs/physics.md section 11 describes, never NaN.
#include <gtest/gtest.h>

#include <thmc/bond.hpp>

#include <cmath>
#include <cstdint>

#include "support/pair_motion.hpp"

namespace {

using V = thmc::Vec3<double>;
using Full = thmc::ContactModel<double, thmc::feature::full>;

bool finite(const V& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const thmc::ContactForces<double>& f) {
  return finite(f.force_i) && finite(f.bond_force_i) && finite(f.torque_i) && finite(f.torque_j);
}

// A state is finite (and its codes in range) when the library's own check accepts it.
bool finite(const Full::State& s) {
  try {
    thmc::validate_state(s);
    return true;
  } catch (const thmc::invalid_argument&) {
    return false;
  }
}

/// A contact loaded in shear and rolling along +x: overlapping grains with an intact bond.
Full::State loaded_contact(thmc::PairKinematics<double>& k, double dt) {
  const auto p = thmc::ContactParameters<double>{};
  Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond(2e5, 1e-4, 1e3, 1e4, 9e-5));
  s = Full::step(p, s, k, 0.0, 0).state;
  k.velocity_i = {0, 0.1, 0.05};
  k.angular_velocity_i = {0, 300, -200};
  for (int n = 1; n <= 10; ++n) {
    thmc_test::drift(k, dt);
    s = Full::step(p, s, k, dt, n).state;
  }
  k.velocity_i = {};
  k.angular_velocity_i = {};
  return s;
}

TEST(DegenerateFrame, CoincidentCentresOnAFirstCallTakePlusZ) {
  const auto p = thmc::ContactParameters<double>{};
  auto k = thmc_test::pair_at(1e-4, 1.2e-4, 0.0);  // both centres at the origin
  k.velocity_i = {0.1, -0.2, 0.3};
  k.angular_velocity_j = {10, 20, 30};
  for (const bool bonded : {false, true}) {
    Full::State s{};
    if (bonded) s = Full::create_bond(s, thmc_test::test_bond());
    const auto r = Full::step(p, s, k, 1e-8, 1);
    EXPECT_TRUE(finite(r.forces)) << "bonded " << bonded;
    EXPECT_TRUE(finite(r.state)) << "bonded " << bonded;
    EXPECT_EQ(r.state.normal.x, 0.0);
    EXPECT_EQ(r.state.normal.y, 0.0);
    EXPECT_EQ(r.state.normal.z, 1.0);
    // Overlap r_i + r_j along +z: the grains push i towards -z.
    EXPECT_LT(r.forces.force_i.z, 0.0);
    EXPECT_NEAR(r.state.gap, -2.2e-4, 1e-20);
  }
}

TEST(DegenerateFrame, CoincidentCentresKeepThePreviousNormal) {
  const auto p = thmc::ContactParameters<double>{};
  const double dt = 1e-8;
  auto k = thmc_test::pair_at(1e-4, 1e-4, 2e-4 - 1e-7, V{0.6, 0.8, 0});
  const Full::State s = loaded_contact(k, dt);
  ASSERT_GT(thmc::norm(s.particle_shear_force), 0.0);
  ASSERT_GT(thmc::norm(s.bond_shear_force), 0.0);
  const V previous = s.normal;
  k.position_j = k.position_i;  // the centres meet
  for (const bool in_place : {false, true}) {
    Full::State t = s;
    thmc::ContactForces<double> f{};
    if (in_place) f = Full::update(p, t, k, dt, 20);
    else {
      const auto r = Full::step(p, s, k, dt, 20);
      f = r.forces;
      t = r.state;
    }
    EXPECT_TRUE(finite(f)) << "in place " << in_place;
    EXPECT_TRUE(finite(t)) << "in place " << in_place;
    EXPECT_EQ(t.normal.x, previous.x);
    EXPECT_EQ(t.normal.y, previous.y);
    EXPECT_EQ(t.normal.z, previous.z);
    // The grains' normal force acts along the kept normal, pushing i away from j's side.
    EXPECT_LT(thmc::dot(f.force_i - f.bond_force_i, previous), 0.0);
  }
}

TEST(DegenerateFrame, AReversedNormalKeepsTheHistoryVectors) {
  const auto p = thmc::ContactParameters<double>{};
  const double dt = 1e-8;
  auto k = thmc_test::pair_at(1e-4, 1e-4, 2e-4 - 1e-7, V{0, 0, 1});
  const Full::State s = loaded_contact(k, dt);
  ASSERT_TRUE(Full::bonded(s));
  // j jumps to the other side of i: the normal flips from +z to -z within one step.
  k.position_j = k.position_i - (k.position_j - k.position_i);
  const auto r = Full::step(p, s, k, dt, 20);
  EXPECT_TRUE(finite(r.forces));
  EXPECT_TRUE(finite(r.state));
  EXPECT_NEAR(thmc::dot(r.state.normal, s.normal), -1.0, 1e-15);
  // No motion this step: the tangential history vectors are kept as they were (tangent to both
  // normals), unless the envelope broke the bond.
  const auto same = [](const V& a, const V& b) { return thmc::norm(a - b) <= 1e-15 * thmc::norm(b); };
  const auto parallel = [](const V& a, const V& b) {
    return thmc::norm(thmc::cross(a, b)) <= 1e-12 * thmc::norm(a) * thmc::norm(b);
  };
  // (The grains' sliders may cap the particle vectors at their limits: same direction, no longer.)
  EXPECT_TRUE(parallel(r.state.particle_shear_force, s.particle_shear_force));
  EXPECT_LE(thmc::norm(r.state.particle_shear_force), thmc::norm(s.particle_shear_force) * (1 + 1e-15));
  EXPECT_TRUE(parallel(r.state.particle_rolling_moment, s.particle_rolling_moment));
  EXPECT_LE(thmc::norm(r.state.particle_rolling_moment), thmc::norm(s.particle_rolling_moment) * (1 + 1e-15));
  if (Full::bonded(r.state)) {
    EXPECT_TRUE(same(r.state.bond_shear_force, s.bond_shear_force));
    EXPECT_TRUE(same(r.state.bond_rolling_moment, s.bond_rolling_moment));
  }
}

TEST(DegenerateFrame, NearlyReversedNormalsStayFinite) {
  // Normals within a few rounding units of reversal, on both sides of the threshold.
  const auto p = thmc::ContactParameters<double>{};
  const double dt = 1e-8;
  for (const double tilt : {0.0, 1e-300, 1e-16, 1e-9, 1e-8, 1e-7, 1e-6}) {
    auto k = thmc_test::pair_at(1e-4, 1e-4, 2e-4 - 1e-7, V{0, 0, 1});
    const Full::State s = loaded_contact(k, dt);
    const V d = k.position_j - k.position_i;
    k.position_j = k.position_i + V{tilt * thmc::norm(d), 0, -thmc::norm(d)};
    k.velocity_j = {0.3, 0.1, -0.2};
    k.angular_velocity_i = {5, 6, 7};
    const auto r = Full::step(p, s, k, dt, 20);
    EXPECT_TRUE(finite(r.forces)) << "tilt " << tilt;
    EXPECT_TRUE(finite(r.state)) << "tilt " << tilt;
    // History magnitudes are not inflated by the near-singular rotation.
    EXPECT_LE(thmc::norm(r.state.particle_rolling_moment), 1.5 * thmc::norm(s.particle_rolling_moment) + 1e-12)
        << "tilt " << tilt;
  }
}

}  // namespace
