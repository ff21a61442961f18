#include <thmc/bond.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "support/pair_motion.hpp"

namespace {

using thmc_test::V;
using Full = thmc::ContactModel<double, thmc::feature::full>;
using ParticleOnly = thmc::ContactModel<double, thmc::feature::particle_only>;
constexpr double kPi = 3.14159265358979323846;

thmc::ContactParameters<double> defaults() { return {}; }

TEST(ParticlePart, NormalForceIsLinearInOverlapAndNeverTensile) {
  const auto p = defaults();
  const double ri = 1e-4, rj = 2e-4, overlap = 1e-6;
  const double R = 2 * ri * rj / (ri + rj);  // docs/physics.md section 2
  auto k = thmc_test::pair_at(ri, rj, ri + rj - overlap, {0, 0, 1});
  const auto r = ParticleOnly::step(p, ParticleOnly::State{}, k, 1e-8, 0);
  EXPECT_NEAR(r.forces.force_i.z, -2 * 7e8 * R * overlap, 1e-12 * 2 * 7e8 * R * overlap);
  EXPECT_EQ(r.forces.force_i.x, 0.0);
  // Apart: no force at all, history cleared.
  k.position_j = {0, 0, ri + rj + 1e-7};
  const auto apart = ParticleOnly::step(p, r.state, k, 1e-8, 1);
  EXPECT_EQ(thmc::norm(apart.forces.force_i), 0.0);
  EXPECT_EQ(thmc::norm(apart.state.particle_shear_force), 0.0);
}

TEST(ParticlePart, ShearGrowsWithStiffnessThenSlidesAtTheCoulombCap) {
  const auto p = defaults();
  const double r = 1e-4, overlap = 1e-6, dt = 1e-8, v = 1.0;
  auto k = thmc_test::pair_at(r, r, 2 * r - overlap, {0, 0, 1});
  k.velocity_i = {v, 0, 0};
  const double kn = 2 * p.particle.youngs_modulus * r, fn = kn * overlap, ks = kn / p.particle.stiffness_ratio;
  ParticleOnly::State s{};
  auto out = ParticleOnly::step(p, s, k, dt, 0);
  EXPECT_NEAR(out.forces.force_i.x, -ks * v * dt, 1e-12 * ks * v * dt);  // first increment, opposing the slip
  for (int i = 0; i < 2000; ++i) out = ParticleOnly::step(p, out.state, k, dt, i);
  EXPECT_NEAR(std::fabs(out.state.particle_shear_force.x), p.particle.friction * fn, 1e-12 * fn);
  EXPECT_LT(out.state.particle_shear_force.x, 0.0);
}

TEST(ParticlePart, RollingAndTwistingMomentsAreCapped) {
  const auto p = defaults();
  const double r = 1e-4, overlap = 1e-6, dt = 1e-8;
  auto k = thmc_test::pair_at(r, r, 2 * r - overlap, {0, 0, 1});
  k.angular_velocity_i = {5000.0, 0, 2000.0};  // rolling about x, twisting about z
  const double fn = 2 * p.particle.youngs_modulus * r * overlap, Rc = p.particle.rolling_coefficient * r;
  ParticleOnly::StepResult out{};
  for (int i = 0; i < 20000; ++i) out = ParticleOnly::step(p, out.state, k, dt, i);
  EXPECT_NEAR(thmc::norm(out.state.particle_rolling_moment), 0.25 * 4 * fn * Rc, 1e-12 * fn * Rc);
  EXPECT_NEAR(std::fabs(out.state.particle_twisting_moment), 0.65 * 0.5 * fn * Rc, 1e-12 * fn * Rc);
}

TEST(BondPart, NormalSpringCarriesTensionAndCompression) {
  const auto p = defaults();
  const double r = 1e-4, gap = 2e-6, dt = 1e-8, v = 1e-2;
  const auto b = thmc_test::test_bond();
  auto k = thmc_test::pair_at(r, r, 2 * r + gap);
  Full::State s = Full::create_bond(Full::State{}, b);
  k.velocity_j = {v, 0, 0};  // separating: tension
  Full::StepResult out = Full::step(p, s, k, 0.0, 0);  // initial evaluation: records the frame
  const double gap0 = thmc::surface_gap(k.position_i, k.position_j, r, r);  // gap to the rounding of x
  const int n = 50;
  for (int i = 0; i < n; ++i) {
    thmc_test::drift(k, dt);
    out = Full::step(p, out.state, k, dt, i);
  }
  // F_n,b = -K_nb * extension (tension negative), the extension measured from the positions;
  // the force on i points towards j (+x).
  const double extension = thmc::surface_gap(k.position_i, k.position_j, r, r) - gap0;
  EXPECT_NEAR(extension, v * dt * n, 1e-9 * v * dt * n);  // the drift, to the rounding of x
  EXPECT_NEAR(out.state.bond_normal_force, -b.normal_stiffness * extension, 1e-12 * b.normal_stiffness * extension);
  EXPECT_NEAR(out.forces.force_i.x, b.normal_stiffness * extension, 1e-12 * b.normal_stiffness * extension);
  EXPECT_EQ(out.forces.bond_force_i.x, out.forces.force_i.x);  // no particle contact: all bond
  // Reverse: the spring unloads along the same line (no energy created or lost).
  k.velocity_j = {-v, 0, 0};
  for (int i = 0; i < n; ++i) {
    thmc_test::drift(k, dt);
    out = Full::step(p, out.state, k, dt, n + i);
  }
  const double left = thmc::surface_gap(k.position_i, k.position_j, r, r) - gap0;
  EXPECT_NEAR(out.state.bond_normal_force, -b.normal_stiffness * left, 1e-12 * b.normal_stiffness * extension);
  EXPECT_LT(std::fabs(left), 1e-9 * extension);  // back where it formed, to the rounding of x
}

TEST(BondPart, ShearAndTwistingStiffnessesFollowPoissonsRatio) {
  const auto p = defaults();
  const double r = 1e-4, dt = 1e-8;
  const auto b = thmc_test::test_bond();
  auto k = thmc_test::pair_at(r, r, 2 * r + 1e-6);
  k.velocity_i = {0, 1e-3, 0};
  k.angular_velocity_i = {2.0, 0, 0};  // twisting about the normal x
  const auto out = Full::step(p, Full::create_bond(Full::State{}, b), k, dt, 0);
  const double nu = p.bond.poisson_ratio;
  EXPECT_NEAR(out.state.bond_shear_force.y, -b.normal_stiffness / (2 * (1 + nu)) * 1e-3 * dt, 1e-25);
  EXPECT_NEAR(out.state.bond_twisting_moment, -b.rolling_stiffness / (1 + nu) * 2.0 * dt, 1e-25);
}

TEST(BondPart, BreaksInTensionAtThePredictedStepAndNeverReforms) {
  const auto p = defaults();
  const double r = 1e-4, dt = 1e-8, v = 1e-2;
  const auto b = thmc_test::test_bond();
  auto k = thmc_test::pair_at(r, r, 2 * r);
  k.velocity_j = {v, 0, 0};
  Full::StepResult out = Full::step(p, Full::create_bond(Full::State{}, b), k, 0.0, 0);
  // Pure tension: broken once K_nb * v * dt * (i + 1) >= R_nt (envelope tip, S <= 0).
  const auto expected_step = static_cast<std::int64_t>(std::ceil(b.tensile_resistance / (b.normal_stiffness * v * dt))) - 1;
  std::int64_t i = 0;
  for (; i < 100000 && Full::bonded(out.state); ++i) {
    thmc_test::drift(k, dt);
    out = Full::step(p, out.state, k, dt, i);
  }
  ASSERT_EQ(out.state.bond_status, thmc::BondStatus::broken);
  EXPECT_NEAR(static_cast<double>(out.state.breakage_step), static_cast<double>(expected_step), 1.0);
  EXPECT_EQ(out.state.failure_side, thmc::FailureSide::tension);
  EXPECT_EQ(out.state.failure_term, thmc::FailureTerm::normal);
  EXPECT_EQ(thmc::norm(out.forces.bond_force_i), 0.0);
  // Push the grains back together: only the particle part answers.
  k.velocity_j = {-v, 0, 0};
  k.position_j = {2 * r - 1e-7, 0, 0};
  out = Full::step(p, out.state, k, dt, i);
  EXPECT_EQ(out.state.bond_status, thmc::BondStatus::broken);
  EXPECT_EQ(thmc::norm(out.forces.bond_force_i), 0.0);
  EXPECT_LT(out.forces.force_i.x, 0.0);
}

TEST(BondPart, ShearFailureIsReportedOnTheCompressionSide) {
  const auto p = defaults();
  const double r = 1e-4, dt = 1e-8;
  const auto b = thmc_test::test_bond(2e5, 1e-4, 0.01, 0.05, 9e-5);  // ellipse centre at F_n = 0.02 N
  auto k = thmc_test::pair_at(r, r, 2 * r + 1e-6);
  k.velocity_j = {-1e-2, 0, 0};  // compress the bond to 0.03 N (1.5e-7 m, the grains stay apart)
  Full::StepResult out = Full::step(p, Full::create_bond(Full::State{}, b), k, 0.0, 0);
  for (int i = 0; i < 1500; ++i) {
    thmc_test::drift(k, dt);
    out = Full::step(p, out.state, k, dt, i);
  }
  ASSERT_TRUE(Full::bonded(out.state));
  ASSERT_NEAR(out.state.bond_normal_force, 0.03, 1e-9);
  k.velocity_j = {0, 0, 0};
  k.velocity_i = {0, 0, 1.0};  // then shear: R_s = 0.145 sqrt(4 (0.01 + 0.03)(0.05 - 0.03)) = 8.2e-3 N
  int i = 0;
  for (; i < 100000 && Full::bonded(out.state); ++i) out = Full::step(p, out.state, k, dt, 1500 + i);
  ASSERT_EQ(out.state.bond_status, thmc::BondStatus::broken);
  EXPECT_EQ(out.state.failure_side, thmc::FailureSide::compression);
  EXPECT_EQ(out.state.failure_term, thmc::FailureTerm::shear);
  // Independent count: the shear force grows by K_sb v dt per step until it reaches R_s.
  const double ks = b.normal_stiffness / (2 * (1 + p.bond.poisson_ratio));
  const double rs = 0.145 * std::sqrt(4 * (0.01 + 0.03) * (0.05 - 0.03));
  EXPECT_EQ(i, static_cast<int>(std::ceil(rs / (ks * 1.0 * dt))));
}

TEST(Environment, RisingSalinityWeakensAndSoftensALoadedBondUntilItBreaks) {
  // A bond formed at 278 K, 10 MPa, 0 wt%, held in tension at 60 % of its strength; salinity then
  // rises (chemical injection) without rebuilding the contact. Stiffness follows E_b, resistances
  // follow sigma A_b, and the bond fails at the first step after its strength drops below the load.
  using Env = thmc::ContactModel<double, thmc::feature::all>;
  const auto p = defaults();
  const double r = 1e-4, dt = 1e-9;
  const thmc::BondParameters<double> bp{};
  const auto h0 = thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 0.0});
  const auto props = thmc::bond_properties(r, r, 0.0, bp, h0);
  auto k = thmc_test::pair_at(r, r, 2 * r);
  Env::State s = Env::step(p, Env::create_bond(Env::State{}, props, h0.youngs_modulus), k, 0.0, 0).state;
  // Pull to 60 % of R_nt.
  const double target = 0.6 * props.tensile_resistance;
  k.velocity_j = {1e-2, 0, 0};
  int i = 0;
  while (-s.bond_normal_force < target && i < 10000000) {
    thmc_test::drift(k, dt);
    s = Env::step(p, s, k, dt, i++).state;
  }
  k.velocity_j = {};
  const double load = -s.bond_normal_force;
  ASSERT_TRUE(Env::bonded(s));
  double broke_at = -1;
  for (double w = 0.5; w <= 10.0; w += 0.5) {
    const auto h = thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, w});
    const Env::State before = s;
    s = Env::update_environment(s, h);
    // Independent check of the update: stiffness scales with E_b, resistance = sigma_t pi R_b^2.
    EXPECT_NEAR(s.bond.normal_stiffness / before.bond.normal_stiffness,
                h.youngs_modulus / before.bond_youngs_modulus, 1e-14);
    EXPECT_NEAR(s.bond.tensile_resistance, h.tensile_strength * kPi * props.bond_radius * props.bond_radius,
                1e-12 * s.bond.tensile_resistance);
    EXPECT_EQ(s.bond_normal_force, before.bond_normal_force);  // forces carry over
    s = Env::step(p, s, k, dt, i++).state;
    if (!Env::bonded(s)) {
      broke_at = w;
      EXPECT_LT(s.bond.tensile_resistance, load);
      EXPECT_EQ(s.failure_side, thmc::FailureSide::tension);
      break;
    }
    EXPECT_GT(s.bond.tensile_resistance, load);
  }
  // sigma_t(w) falls from 5.725 MPa (0 wt%) to 2.778 MPa (10 wt%), docs/physics.md section 7: a load at
  // 60 % of the 0 wt% strength (3.4 MPa equivalent) is exceeded between 6 and 10 wt%.
  EXPECT_GT(broke_at, 6.0);
  EXPECT_LT(broke_at, 10.0);
}

TEST(ContactLaw, StepIsPureAndDeterministic) {
  const auto p = defaults();
  const double r = 1e-4;
  auto k = thmc_test::pair_at(r, 1.5 * r, 2.5 * r - 1e-6, V{1, 2, 2} * (1.0 / 3));
  k.velocity_i = {0.01, -0.02, 0.005};
  k.angular_velocity_j = {3, 1, -2};
  Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond());
  for (int i = 0; i < 10; ++i) s = Full::step(p, s, k, 1e-8, i).state;
  const Full::State before = s;
  const auto a = Full::step(p, s, k, 1e-8, 10);
  const auto b = Full::step(p, s, k, 1e-8, 10);
  EXPECT_EQ(std::memcmp(&before, &s, sizeof s), 0);
  EXPECT_EQ(std::memcmp(&a.state, &b.state, sizeof a.state), 0);
  EXPECT_EQ(std::memcmp(&a.forces, &b.forces, sizeof a.forces), 0);
}

TEST(ContactLaw, InPlaceUpdateEqualsThePureStep) {
  // Same motion through step() and update(): bit-identical states and forces at every step,
  // through overlap, bond loading and breakage.
  const auto p = defaults();
  const double r = 1e-4, dt = 1e-8;
  auto k = thmc_test::pair_at(r, 1.2 * r, 2.2 * r - 2e-7, V{0, 0.6, 0.8});
  k.velocity_j = {0.5, 0.8, 1.5};
  k.angular_velocity_i = {100, -50, 30};
  Full::State pure = Full::create_bond(Full::State{}, thmc_test::test_bond(2e5, 1e-4, 0.05, 0.5, 9e-5));
  Full::State in_place = pure;
  bool broke = false;
  for (int i = 0; i < 3000; ++i) {
    k.position_j += k.velocity_j * dt;
    const auto a = Full::step(p, pure, k, dt, i);
    const auto f = Full::update(p, in_place, k, dt, i);
    pure = a.state;
    ASSERT_EQ(std::memcmp(&pure, &in_place, sizeof pure), 0) << "step " << i;
    ASSERT_EQ(std::memcmp(&a.forces, &f, sizeof f), 0) << "step " << i;
    broke = broke || !Full::bonded(pure);
  }
  EXPECT_TRUE(broke);
}

TEST(ContactLaw, SwappingTheSpheresMirrorsForcesAndTorques) {
  const auto p = defaults();
  const double ri = 1e-4, rj = 1.7e-4, dt = 1e-8;
  auto kij = thmc_test::pair_at(ri, rj, ri + rj - 5e-7, V{0.6, 0, 0.8});
  kij.velocity_i = {0.02, 0.01, -0.01};
  kij.angular_velocity_i = {10, -5, 3};
  kij.angular_velocity_j = {-2, 4, 1};
  thmc::PairKinematics<double> kji{kij.position_j, kij.position_i, kij.velocity_j, kij.velocity_i,
                                   kij.angular_velocity_j, kij.angular_velocity_i, rj, ri};
  Full::StepResult a{}, b{};
  a.state = b.state = Full::create_bond(Full::State{}, thmc_test::test_bond());
  for (int i = 0; i < 500; ++i) {
    a = Full::step(p, a.state, kij, dt, i);
    b = Full::step(p, b.state, kji, dt, i);
  }
  const double f = thmc::norm(a.forces.force_i), t = thmc::norm(a.forces.torque_i) + thmc::norm(a.forces.torque_j);
  ASSERT_GT(f, 0.0);
  EXPECT_LT(thmc::norm(a.forces.force_i + b.forces.force_i), 1e-12 * f);
  EXPECT_LT(thmc::norm(a.forces.torque_i - b.forces.torque_j), 1e-12 * t);
  EXPECT_LT(thmc::norm(a.forces.torque_j - b.forces.torque_i), 1e-12 * t);
}

// Load the bond (and the overlapping particle part) in shear, rolling and twisting; then rotate
// the whole pair rigidly through large angles: magnitudes unchanged, vectors rotate with it. Each
// velocity convention with the law for it: a half-step host passes the chord velocities
// (x_n - x_(n-1)) / dt, an on-step host the exact velocities at x_n.
template <class Model>
void expect_objective_under_rigid_rotation(bool chord_velocities) {
  const typename Model::Parameters p = defaults();
  const double ri = 1e-4, rj = 1.3e-4, dt = 1e-7;
  auto k = thmc_test::pair_at(ri, rj, ri + rj - 2e-7, {0, 0, 1});
  auto b = thmc_test::test_bond(2e5, 1e-4, 1e3, 1e4, 9e-5);  // strong: stays intact
  typename Model::StepResult out = Model::step(p, Model::create_bond(typename Model::State{}, b), k, 0.0, 0);
  k.velocity_i = {0.2, 0.08, 0.05};  // ~4e-7 m of shear and 1e-7 m of normal displacement
  k.angular_velocity_i = {500, -300, 800};
  for (int i = 0; i < 20; ++i) {
    thmc_test::drift(k, dt);
    out = Model::step(p, out.state, k, dt, i);
  }
  k.velocity_i = {};
  k.angular_velocity_i = {};
  const typename Model::State loaded = out.state;
  ASSERT_GT(thmc::norm(loaded.bond_shear_force), 0.0);
  ASSERT_GT(thmc::norm(loaded.particle_rolling_moment), 0.0);
  ASSERT_NE(loaded.bond_twisting_moment, 0.0);

  const V axis = V{1, 2, 3} * (1 / std::sqrt(14.0));
  const double omega = 2e4;  // rad/s: 2e-3 rad per step
  const int steps = 10000;   // 20 rad in total
  const V xi0 = k.position_i, xj0 = k.position_j, c{0.3e-4, -0.2e-4, 0.5e-4};
  typename Model::StepResult rot{};
  rot.state = loaded;
  for (int s = 1; s <= steps; ++s) {
    const double a = omega * dt * s;
    const V before_i = k.position_i, before_j = k.position_j;
    k.position_i = c + thmc_test::rotate(xi0 - c, axis, a);
    k.position_j = c + thmc_test::rotate(xj0 - c, axis, a);
    if (chord_velocities) {
      k.velocity_i = (k.position_i - before_i) * (1 / dt);
      k.velocity_j = (k.position_j - before_j) * (1 / dt);
    } else {
      k.velocity_i = thmc::cross(axis * omega, k.position_i - c);
      k.velocity_j = thmc::cross(axis * omega, k.position_j - c);
    }
    k.angular_velocity_i = k.angular_velocity_j = axis * omega;
    rot = Model::step(p, rot.state, k, dt, 100 + s);
  }
  const double a = omega * dt * steps;
  // Tolerances: the frame follows the pair to third order per step (smallest rotation + spin about
  // the normal): 1.9e-6 after 20 rad in 2e-3 rad steps (9.6e-7 for the half-step law, whose spin is
  // taken about the mid-step normal). A half-step host's shear springs see the chord of each
  // step's turn; the law takes it to the measure of the spins' turn (1 - (|w| dt)^2 / 12), so a
  // rigid rotation makes no slip: 1.4e-10 of the force after 20 rad (the law before: 9.8e-4, the
  // chord against the arc, d delta^3 / 24 per step; before that 6x more, the history turned with
  // the pair at b but incremented at m).
  const bool shear_chord = chord_velocities;
  auto expect_rotated = [&](const V& now, const V& before, const char* what) {
    const double m = thmc::norm(before);
    const bool shear = std::string(what).find("shear") != std::string::npos;
    const double magnitude_tol = shear && shear_chord ? 1e-9 : 1e-12;
    const double direction_tol = 1e-5;
    EXPECT_NEAR(thmc::norm(now), m, magnitude_tol * m) << what;
    EXPECT_LT(thmc::norm(now - thmc_test::rotate(before, axis, a)), direction_tol * m) << what;
    std::printf("%s, %s: |F| rel change %.3g, direction error %.3g\n", Model::velocity_timing::name, what,
                thmc::norm(now) / m - 1, thmc::norm(now - thmc_test::rotate(before, axis, a)) / m);
  };
  expect_rotated(rot.state.bond_shear_force, loaded.bond_shear_force, "bond shear");
  expect_rotated(rot.state.particle_shear_force, loaded.particle_shear_force, "particle shear");
  expect_rotated(rot.state.bond_rolling_moment, loaded.bond_rolling_moment, "bond rolling");
  expect_rotated(rot.state.particle_rolling_moment, loaded.particle_rolling_moment, "particle rolling");
  EXPECT_NEAR(rot.state.bond_twisting_moment, loaded.bond_twisting_moment, 1e-12 * std::fabs(loaded.bond_twisting_moment));
  ASSERT_GT(loaded.bond_normal_force, 0.0);
  EXPECT_NEAR(rot.state.bond_normal_force, loaded.bond_normal_force, 1e-12 * loaded.bond_normal_force);
}

TEST(ContactLaw, LoadedContactIsObjectiveUnderLargeRigidRotations) {
  expect_objective_under_rigid_rotation<Full>(true);
  expect_objective_under_rigid_rotation<thmc::ContactModel<double, thmc::feature::full | thmc::feature::on_step_velocities>>(
      false);
}

TEST(ContactLaw, SwitchedOffFeaturesTakeNoSpace) {
  using thmc::ContactState;
  namespace f = thmc::feature;
  constexpr std::size_t vec = 3 * sizeof(double), real = sizeof(double);
  // particle-only without rolling/twisting: the frame (normal, gap) + shear history only.
  EXPECT_EQ(sizeof(ContactState<double, 0>), 2 * vec + real);
  EXPECT_EQ(sizeof(ContactState<double, f::rolling>), 3 * vec + real);
  EXPECT_EQ(sizeof(ContactState<double, f::particle_only>), 3 * vec + 2 * real);
  // Each of rolling and twisting adds its particle and bond histories, and nothing else.
  EXPECT_EQ(sizeof(ContactState<double, f::full>) - sizeof(ContactState<double, f::bond>), 2 * vec + 2 * real);
  EXPECT_EQ(sizeof(ContactState<double, f::all>) - sizeof(ContactState<double, f::full>), real);
  // The bond's three codes (status, failure side and term) are one byte each and share one word.
  static_assert(sizeof(thmc::BondStatus) == 1 && sizeof(thmc::FailureSide) == 1 && sizeof(thmc::FailureTerm) == 1);
  EXPECT_EQ(sizeof(ContactState<double, f::bond>), 144u);
  static_assert(std::is_trivially_copyable_v<ContactState<double, f::all>>);
  static_assert(std::is_trivially_copyable_v<ContactState<float, f::full>>);
}

TEST(ContactLaw, FloatAndLongDoubleInstantiate) {
  thmc::ContactModel<float>::State sf{};
  thmc::PairKinematics<float> kf{{0, 0, 0}, {2e-4f, 0, 0}, {}, {}, {}, {}, 1e-4f, 1.1e-4f};
  sf = thmc::ContactModel<float>::create_bond(sf, {2e5f, 1e-4f, 0.2f, 10.f, 9e-5f});
  const auto rf = thmc::ContactModel<float>::step(thmc::ContactParameters<float>{}, sf, kf, 1e-8f, 0);
  EXPECT_TRUE(std::isfinite(rf.forces.force_i.x));
  thmc::ContactModel<long double>::State sl{};
  thmc::PairKinematics<long double> kl{{0, 0, 0}, {1.9e-4L, 0, 0}, {}, {}, {}, {}, 1e-4L, 1e-4L};
  const auto rl = thmc::ContactModel<long double>::step(thmc::ContactParameters<long double>{}, sl, kl, 1e-8L, 0);
  EXPECT_LT(rl.forces.force_i.x, 0.0L);
  (void)kPi;
}

TEST(ContactParameters, ValidationNamesTheField) {
  auto p = defaults();
  p.particle.friction = -0.1;
  try {
    thmc::validate(p);
    FAIL() << "expected thmc::invalid_argument";
  } catch (const thmc::invalid_argument& e) {
    EXPECT_EQ(e.parameter(), "particle.friction");
    EXPECT_NE(std::string(e.what()).find("-0.1"), std::string::npos);
  }
  p = defaults();
  p.bond.poisson_ratio = 0.7;
  EXPECT_THROW(thmc::validate(p), thmc::invalid_argument);
  p = defaults();
  p.particle.youngs_modulus = std::nan("");
  EXPECT_THROW(thmc::validate(p), thmc::invalid_argument);
}

}  // namespace
