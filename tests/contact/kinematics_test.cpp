#include <thmc/contact/kinematics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>

namespace {

using V = thmc::Vec3<double>;

V random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

TEST(ContactFrame, RigidMotionOfThePairGivesNoRelativeMotion) {
  // Any rigid motion (translation U + rotation Omega) must give zero tangential, rolling and
  // twisting rates and zero approach rate, for any gap (bonded pairs may sit apart).
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const V xi = random_vector(rng, 1e-3), U = random_vector(rng, 1.0), Omega = random_vector(rng, 100.0);
    const double ri = 1e-4 * (1 + trial % 5), rj = 2e-4;
    V dir = random_vector(rng, 1.0);
    dir *= 1 / thmc::norm(dir);
    const double gap = 1e-5 * ((trial % 7) - 3);
    const V xj = xi + dir * (ri + rj + gap);
    thmc::PairKinematics<double> k{xi, xj, U + thmc::cross(Omega, xi), U + thmc::cross(Omega, xj), Omega, Omega, ri, rj};
    const auto f = thmc::contact_frame(k);
    const double scale = thmc::norm(U) + thmc::norm(Omega) * 1e-3;
    EXPECT_NEAR(f.gap, gap, 1e-18);
    EXPECT_NEAR(f.approach_rate, 0.0, 1e-14 * scale);
    EXPECT_NEAR(thmc::norm(f.tangential_velocity), 0.0, 1e-14 * scale);
    EXPECT_NEAR(thmc::norm(f.rolling_rate), 0.0, 1e-14);
    EXPECT_NEAR(f.twisting_rate, 0.0, 1e-14);
    EXPECT_NEAR(f.mean_spin, thmc::dot(Omega, f.normal), 1e-12);
  }
}

TEST(ContactFrame, SlidingAndRollingAreSeparated) {
  // j fixed, i slides along x over it at speed v without spinning: tangential velocity v,
  // no rolling; then i rolls without slipping on fixed j: no tangential velocity at the contact.
  const double r = 1e-3, v = 0.2;
  thmc::PairKinematics<double> k{{0, 0, 0}, {0, 0, 2 * r}, {v, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, r, r};
  auto f = thmc::contact_frame(k);
  EXPECT_DOUBLE_EQ(f.tangential_velocity.x, v);
  EXPECT_DOUBLE_EQ(thmc::norm(f.rolling_rate), 0.0);
  // rolling on top of... i below j: contact point at +z of i; rolling without slip: v + w x (r e_z) = 0.
  k.angular_velocity_i = {0, -v / r, 0};
  f = thmc::contact_frame(k);
  EXPECT_NEAR(thmc::norm(f.tangential_velocity), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(f.rolling_rate.y, -v / r);
}

TEST(CarryTangential, RotationKeepsMagnitudeAndFollowsTheNormal) {
  // Rotate a tangential vector through a large total angle in many small steps about an axis
  // perpendicular to the normal: magnitude unchanged, direction equals the exact rotation.
  const V axis{0, 0, 1};
  const double dt = 1e-3, omega = 2.0;  // 2e-3 rad per step
  V n{1, 0, 0};
  V h{0, 3.5, -1.25};
  h -= n * thmc::dot(h, n);
  const double m0 = thmc::norm(h);
  const int steps = 20000;  // 40 rad in total
  thmc::ContactFrame<double> f{};
  for (int s = 1; s <= steps; ++s) {
    f.normal = thmc::rotate_about(V{1, 0, 0}, axis, omega * dt * s);
    f.mean_spin = 0;
    h = thmc::carry_tangential(h, n, f, dt);
    n = f.normal;
  }
  EXPECT_NEAR(thmc::norm(h), m0, 1e-12 * m0);
  const V exact = thmc::rotate_about(V{0, 3.5, -1.25}, axis, omega * dt * steps);
  EXPECT_NEAR(thmc::norm(h - exact), 0.0, 1e-10 * m0);
}

TEST(CarryTangential, SpinAboutTheNormalIsFollowed) {
  const V n{0, 0, 1};
  V h{1, 0, 0};
  thmc::ContactFrame<double> f{};
  f.normal = n;
  f.mean_spin = 5.0;
  f.mean_angular_velocity = n * 5.0;  // a frame as contact_frame builds it: mean_spin = w_mean . n
  const double dt = 1e-4;
  for (int s = 0; s < 10000; ++s) h = thmc::carry_tangential(h, n, f, dt);  // 5 rad
  EXPECT_NEAR(h.x, std::cos(5.0), 1e-12);
  EXPECT_NEAR(h.y, std::sin(5.0), 1e-12);
  EXPECT_NEAR(thmc::norm(h), 1.0, 1e-13);
}

}  // namespace

namespace {

TEST(CarryTangential, NormalComponentStaysAtRoundingLevel) {
  // A history vector carried through many random small tilts and spins keeps |v . n| at the
  // rounding level of |v| (it does not accumulate), and its magnitude.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  V n{0, 0, 1}, h{2.0, -1.0, 0.0};
  const double m0 = thmc::norm(h);
  double worst = 0;
  thmc::ContactFrame<double> f{};
  for (int s = 0; s < 100000; ++s) {
    V nn = n + V{g(rng), g(rng), g(rng)} * 1e-3;
    f.normal = nn * (1 / thmc::norm(nn));
    f.mean_angular_velocity = V{g(rng), g(rng), g(rng)};
    f.mean_spin = thmc::dot(f.mean_angular_velocity, f.normal);
    h = thmc::carry_tangential(h, n, f, 1e-3);
    n = f.normal;
    worst = std::max(worst, std::fabs(thmc::dot(h, n)) / m0);
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_NEAR(thmc::norm(h), m0, 1e-12 * m0);
}

}  // namespace
