// What a host writes around the law (thmc/host.hpp): the surface gap, bond formation, bond events
// and breakage counters, the eq. 25 stress sums, the sphere-on-plane frame, state validation and
// the checked step.
#include <thmc/host.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "support/expect_invalid.hpp"
#include "support/pair_motion.hpp"

namespace {

using V = thmc::Vec3<double>;
using Full = thmc::ContactModel<double, thmc::feature::full>;
using ParticleOnly = thmc::ContactModel<double, thmc::feature::particle_only>;
constexpr double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

V random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// ---- surface gap ----

TEST(SurfaceGap, SymmetricBitForBitAndEqualToTheFramesGap) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(1e-5, 1e-3);
  for (int trial = 0; trial < 2000; ++trial) {
    const double ri = radius(rng), rj = radius(rng);
    const V xi = random_vector(rng, 1e-2);
    V dir = random_vector(rng, 1.0);
    dir *= 1.0 / thmc::norm(dir);
    const V xj = xi + dir * ((ri + rj) * (1.0 + 0.01 * ((trial % 21) - 10) / 10.0));
    const double g_ij = thmc::surface_gap(xi, xj, ri, rj);
    const double g_ji = thmc::surface_gap(xj, xi, rj, ri);
    EXPECT_TRUE(same_bits(g_ij, g_ji)) << g_ij << " vs " << g_ji;
    const thmc::PairKinematics<double> k{xi, xj, {}, {}, {}, {}, ri, rj};
    const thmc::PairKinematics<double> kswap{xj, xi, {}, {}, {}, {}, rj, ri};
    EXPECT_TRUE(same_bits(g_ij, thmc::contact_frame(k).gap));
    EXPECT_TRUE(same_bits(g_ij, thmc::contact_frame(kswap).gap));
    // Against the definition |x_j - x_i| - r_i - r_j evaluated here in long double.
    const long double dx = static_cast<long double>(xj.x) - xi.x, dy = static_cast<long double>(xj.y) - xi.y,
                      dz = static_cast<long double>(xj.z) - xi.z;
    const long double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    EXPECT_NEAR(g_ij, static_cast<double>(d - ri - rj), 4e-16 * static_cast<double>(d));
  }
}

// ---- the sphere-on-plane frame ----

TEST(PlaneContactFrame, EqualsTheFrameOfAHugeSphereBeyondThePlane) {
  // The plane through `point` with unit normal N, sphere i on its positive side. Reference: a sphere
  // j of radius R = 1e6 r whose surface touches the plane at the foot of i's centre, moving with
  // the plane and not turning, evaluated in long double (coordinates ~R: rounding ~1e-19 R = 1e-13 r,
  // 1e-10 of the gap).
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    V N = random_vector(rng, 1.0);
    N *= 1.0 / thmc::norm(N);
    const double r = 1e-3 * (1 + trial % 4);
    const double gap = r * 1e-3 * ((trial % 9) - 4.5);  // overlaps and gaps of up to 4.5e-3 r
    const V point = random_vector(rng, 1e-2);
    const V x = point + random_vector(rng, 1e-2);
    // put the centre at height r + gap above the plane
    const V foot = x - N * thmc::dot(x - point, N);
    const V xi = foot + N * (r + gap);
    const V vi = random_vector(rng, 1.0), wi = random_vector(rng, 100.0), vp = random_vector(rng, 0.5);
    const auto f = thmc::plane_contact_frame(xi, vi, wi, r, point, N, vp);

    using L = long double;
    using VL = thmc::Vec3<L>;
    auto ld = [](const V& v) { return VL{v.x, v.y, v.z}; };
    const L R = 1e6L * r;
    // N normalised again in long double: |N| - 1 ~ 1e-16 in double would shift j's surface by R 1e-16.
    const VL NL = ld(N) * (1.0L / std::sqrt(thmc::dot(ld(N), ld(N))));
    const L h = thmc::dot(ld(xi) - ld(point), NL);  // height of i's centre above the plane
    const VL xj = ld(xi) - NL * (h + R);             // j's centre: its surface touches the plane below i
    const thmc::PairKinematics<L> k{ld(xi), xj, ld(vi), ld(vp), ld(wi), VL{0, 0, 0}, static_cast<L>(r), R};
    const auto g = thmc::contact_frame(k);

    const double tol_v = 1e-12 * (thmc::norm(vi) + thmc::norm(vp) + thmc::norm(wi) * r);
    EXPECT_NEAR(f.normal.x, static_cast<double>(g.normal.x), 1e-15);
    EXPECT_NEAR(f.normal.y, static_cast<double>(g.normal.y), 1e-15);
    EXPECT_NEAR(f.normal.z, static_cast<double>(g.normal.z), 1e-15);
    EXPECT_NEAR(f.normal.x, -N.x, 1e-15);
    EXPECT_NEAR(f.gap, static_cast<double>(g.gap), 1e-9 * std::fabs(static_cast<double>(g.gap)));
    EXPECT_NEAR(f.gap, gap, 1e-12 * r);
    EXPECT_NEAR(f.lever_i, static_cast<double>(g.lever_i), 1e-12 * r);
    EXPECT_NEAR(f.approach_rate, static_cast<double>(g.approach_rate), tol_v);
    EXPECT_NEAR(f.tangential_velocity.x, static_cast<double>(g.tangential_velocity.x), tol_v);
    EXPECT_NEAR(f.tangential_velocity.y, static_cast<double>(g.tangential_velocity.y), tol_v);
    EXPECT_NEAR(f.tangential_velocity.z, static_cast<double>(g.tangential_velocity.z), tol_v);
    EXPECT_NEAR(f.rolling_rate.x, static_cast<double>(g.rolling_rate.x), 1e-12 * thmc::norm(wi));
    EXPECT_NEAR(f.rolling_rate.y, static_cast<double>(g.rolling_rate.y), 1e-12 * thmc::norm(wi));
    EXPECT_NEAR(f.rolling_rate.z, static_cast<double>(g.rolling_rate.z), 1e-12 * thmc::norm(wi));
    EXPECT_NEAR(f.twisting_rate, static_cast<double>(g.twisting_rate), 1e-12 * thmc::norm(wi));
    EXPECT_NEAR(f.mean_spin, static_cast<double>(g.mean_spin), 1e-12 * thmc::norm(wi));
    // Independently: approach rate (v_i - v_p) . n, contact-point slip of i on the plane.
    const V n = -N;
    EXPECT_NEAR(f.approach_rate, thmc::dot(vi - vp, n), tol_v);
    const V slip = vi - vp + thmc::cross(wi, n * (r + gap / 2));
    const V slip_t = slip - n * thmc::dot(slip, n);
    EXPECT_NEAR(f.tangential_velocity.x, slip_t.x, tol_v);
    EXPECT_NEAR(f.tangential_velocity.y, slip_t.y, tol_v);
    EXPECT_NEAR(f.tangential_velocity.z, slip_t.z, tol_v);
  }
}

// ---- bond formation ----

thmc::HydrateProperties<double> test_hydrate() {
  thmc::HydrateProperties<double> h{};
  h.youngs_modulus = 1e9;
  h.compressive_strength = 6e6;
  h.tensile_strength = 1.5e6;
  return h;
}

TEST(FormBond, FormsWithinTheCriticalSlendernessOnceAndOnlyOnce) {
  const thmc::BondParameters<double> bp{};  // lambda 0.9, m_cri 0.05
  const double r1 = 1e-4, r2 = 3e-4;
  const double threshold = bp.critical_slenderness * 2 * bp.radius_multiplier * std::min(r1, r2);  // m_cri w_MH
  const auto h = test_hydrate();
  Full::State s{};
  EXPECT_FALSE(thmc::form_bond<Full>(s, r1, r2, 1.01 * threshold, bp, h));
  EXPECT_FALSE(Full::bonded(s));
  EXPECT_EQ(s.bond_status, thmc::BondStatus::none);
  EXPECT_TRUE(thmc::form_bond<Full>(s, r1, r2, 0.99 * threshold, bp, h));
  ASSERT_TRUE(Full::bonded(s));
  const double rb = bp.radius_multiplier * r1;
  EXPECT_NEAR(s.bond.bond_radius, rb, 1e-15 * rb);
  EXPECT_NEAR(s.bond.tensile_resistance, h.tensile_strength * kPi * rb * rb, 1e-12 * h.tensile_strength * rb * rb);
  EXPECT_NEAR(s.bond.compressive_resistance, h.compressive_strength * kPi * rb * rb,
              1e-12 * h.compressive_strength * rb * rb);
  EXPECT_EQ(s.bond_normal_force, 0.0);
  EXPECT_EQ(s.breakage_step, -1);
  // Already bonded: nothing changes.
  const Full::State before = s;
  EXPECT_FALSE(thmc::form_bond<Full>(s, r1, r2, 0.0, bp, h));
  EXPECT_EQ(std::memcmp(&s.bond, &before.bond, sizeof s.bond), 0);
  // Overlapping pairs always bond.
  Full::State o{};
  EXPECT_TRUE(thmc::form_bond<Full>(o, r1, r2, -0.5 * r1, bp, h));
}

// ---- bond events and breakage counts ----

struct Broken {
  thmc::BondEvent<double> event;
  int events = 0;
  std::int64_t step = -1;
};

/// Steps the kinematics k (updated by `move` each step) until the bond breaks; collects events.
template <class Move>
Broken run_to_break(Full::State s, thmc::PairKinematics<double> k, double dt, int first_step, Move move) {
  const auto p = thmc::ContactParameters<double>{};
  Broken out;
  for (int n = first_step; n < first_step + 200000; ++n) {
    const Full::State before = s;
    s = Full::step(p, s, k, dt, n).state;
    const auto e = thmc::bond_event<Full>(before, s);
    if (e.broke) {
      ++out.events;
      out.event = e;
      out.step = n;
      EXPECT_EQ(s.breakage_step, n);
    }
    if (out.events > 0 && n > out.step + 10) break;  // a few steps after: no second event
    move(k);
  }
  return out;
}

TEST(BondEvent, TensionAndShearBreakagesAreReportedOnceAndCounted) {
  const double r = 1e-4, dt = 1e-8;
  const auto b = thmc_test::test_bond(2e5, 1e-4, 0.01, 0.05, 9e-5);
  const Full::State bonded = Full::create_bond(Full::State{}, b);

  // Tension: pull j away along x at 1 cm/s.
  auto k = thmc_test::pair_at(r, r, 2 * r);
  k.velocity_j = {1e-2, 0, 0};
  const Broken tension = run_to_break(bonded, k, dt, 0, [&](thmc::PairKinematics<double>& kk) {
    kk.position_j += kk.velocity_j * dt;
  });
  ASSERT_EQ(tension.events, 1);
  EXPECT_EQ(tension.event.side, thmc::FailureSide::tension);
  EXPECT_EQ(tension.event.term, thmc::FailureTerm::normal);
  // F_n,b before the failing step n: -K_nb v dt (n - 1) (the first call records the gap; tension
  // negative), just below R_nt in magnitude.
  EXPECT_LT(tension.event.normal_force, 0.0);
  EXPECT_GT(tension.event.normal_force, -b.tensile_resistance);
  EXPECT_NEAR(tension.event.normal_force, -b.normal_stiffness * 1e-2 * dt * (tension.step - 1),
              1e-7 * b.tensile_resistance);
  // Pure tension breaks where K_nb v dt n >= R_nt.
  EXPECT_NEAR(static_cast<double>(tension.step),
              std::ceil(b.tensile_resistance / (b.normal_stiffness * 1e-2 * dt)) - 1, 1.0);

  // Shear under compression: compress to 0.03 N (beyond the ellipse centre 0.02 N), then slide i
  // along z; the bond fails on the compression side by the shear term.
  auto ks = thmc_test::pair_at(r, r, 2 * r + 1e-6);
  Full::State s = bonded;
  ks.velocity_j = {-1e-2, 0, 0};
  const auto p = thmc::ContactParameters<double>{};
  s = Full::step(p, s, ks, 0.0, 0).state;  // initial evaluation: records the gap
  for (int n = 0; n < 1500; ++n) {
    thmc_test::drift(ks, dt);  // 1.5e-7 m of approach in all
    s = Full::step(p, s, ks, dt, n).state;
  }
  ASSERT_TRUE(Full::bonded(s));
  ASSERT_NEAR(s.bond_normal_force, 0.03, 1e-9);
  ks.velocity_j = {0, 0, 0};
  ks.velocity_i = {0, 0, 1.0};
  const Broken shear = run_to_break(s, ks, dt, 1500, [](thmc::PairKinematics<double>&) {});
  ASSERT_EQ(shear.events, 1);
  EXPECT_EQ(shear.event.side, thmc::FailureSide::compression);
  EXPECT_EQ(shear.event.term, thmc::FailureTerm::shear);
  EXPECT_NEAR(shear.event.normal_force, 0.03, 1e-9);

  thmc::BreakageCounts counts;
  counts.add(tension.event);
  counts.add(thmc::BondEvent<double>{});  // no breakage: not counted
  EXPECT_EQ(counts.total(), 1);
  EXPECT_EQ(counts.by_mode[0][0], 1);  // [tension][normal]
  EXPECT_EQ(counts.compressed, 0);
  thmc::BreakageCounts other;
  other.add(shear.event);
  EXPECT_EQ(other.by_mode[1][1], 1);  // [compression][shear]
  EXPECT_EQ(other.compressed, 1);
  counts += other;
  EXPECT_EQ(counts.total(), 2);
  EXPECT_EQ(counts.on_side(thmc::FailureSide::tension), 1);
  EXPECT_EQ(counts.on_side(thmc::FailureSide::compression), 1);
  EXPECT_EQ(counts.compressed, 1);
  // "compressed" counts F_n,b > 0 strictly: a bond broken at F_n,b = 0 is not compressed.
  thmc::BondEvent<double> at_zero{};
  at_zero.broke = true;
  at_zero.side = thmc::FailureSide::tension;
  at_zero.term = thmc::FailureTerm::rolling;
  at_zero.normal_force = 0.0;
  counts.add(at_zero);
  EXPECT_EQ(counts.compressed, 1);
  EXPECT_EQ(counts.by_mode[0][2], 1);  // [tension][rolling]
  EXPECT_EQ(counts.total(), 3);
  std::int64_t sum = 0;
  for (const auto& side : counts.by_mode)
    for (std::int64_t c : side) sum += c;
  EXPECT_EQ(sum, 3);
}

TEST(BondEvent, NoEventWithoutABondPart) {
  ParticleOnly::State a{}, b{};
  const auto e = thmc::bond_event<ParticleOnly>(a, b);
  EXPECT_FALSE(e.broke);
  EXPECT_EQ(e.normal_force, 0.0);
  // Unbonded -> unbonded and intact -> intact are no events either.
  Full::State u{};
  EXPECT_FALSE(thmc::bond_event<Full>(u, u).broke);
  const Full::State i = Full::create_bond(u, thmc_test::test_bond());
  EXPECT_FALSE(thmc::bond_event<Full>(i, i).broke);
}

// ---- eq. 25 stress sums ----

TEST(StressSums, MatchTheHandWrittenSumOfForceTimesBranch) {
  std::mt19937_64 rng(3);
  thmc::StressSums<double> sums;
  double bond[3][3] = {}, grain[3][3] = {};
  for (int c = 0; c < 50; ++c) {
    thmc::ContactForces<double> f{};
    f.force_i = random_vector(rng, 1.0);
    f.bond_force_i = random_vector(rng, 0.5);
    const V l = random_vector(rng, 1e-3);
    sums.add(f, l);
    // force on j: -force_i, of which the bond's -bond_force_i; the grains' the rest.
    const V fb = -f.bond_force_i, fg = f.bond_force_i - f.force_i;
    const double fbv[3] = {fb.x, fb.y, fb.z}, fgv[3] = {fg.x, fg.y, fg.z}, lv[3] = {l.x, l.y, l.z};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        bond[a][b] += fbv[a] * lv[b];
        grain[a][b] += fgv[a] * lv[b];
      }
  }
  // Voigt order xx, yy, zz, xy, xz, yz of the symmetric part.
  const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  for (int q = 0; q < 6; ++q) {
    const double eb = 0.5 * (bond[ia[q]][ib[q]] + bond[ib[q]][ia[q]]);
    const double eg = 0.5 * (grain[ia[q]][ib[q]] + grain[ib[q]][ia[q]]);
    EXPECT_NEAR(sums.bond[q], eb, 1e-15) << q;
    EXPECT_NEAR(sums.grain[q], eg, 1e-15) << q;
  }
}

TEST(StressSums, CompressionIsPositiveAndTheSplitFollowsTheParts) {
  // A bonded pair in tension (bond only) and an overlapping unbonded pair (grains only) along x.
  const auto p = thmc::ContactParameters<double>{};
  const double r = 1e-4, dt = 1e-8;
  auto k = thmc_test::pair_at(r, r, 2 * r + 1e-6);
  k.velocity_j = {1e-2, 0, 0};
  Full::State s = Full::step(p, Full::create_bond(Full::State{}, thmc_test::test_bond()), k, 0.0, 0).state;
  thmc::ContactForces<double> f{};
  for (int n = 0; n < 10; ++n) {
    thmc_test::drift(k, dt);
    const auto res = Full::step(p, s, k, dt, n);
    s = res.state;
    f = res.forces;
  }
  thmc::StressSums<double> sums;
  sums.add(f, k.position_j - k.position_i);
  EXPECT_LT(sums.bond[0], 0.0);  // tension negative
  EXPECT_NEAR(sums.bond[0], s.bond_normal_force * (k.position_j.x - k.position_i.x), 1e-12 * std::fabs(sums.bond[0]));
  EXPECT_EQ(sums.grain[0], 0.0);

  const auto kc = thmc_test::pair_at(r, r, 2 * r - 1e-7);
  const auto c = ParticleOnly::step(p, ParticleOnly::State{}, kc, 0.0, 0);
  thmc::StressSums<double> grains;
  grains.add(c.forces, kc.position_j - kc.position_i);
  const double fn = 2 * p.particle.youngs_modulus * r * 1e-7;  // K_np = 2 E_p R, R = r
  EXPECT_NEAR(grains.grain[0], fn * (2 * r - 1e-7), 1e-9 * fn * r);
  EXPECT_EQ(grains.bond[0], 0.0);
}

// ---- validate_state ----

TEST(ValidateState, RejectsNonFiniteFieldsNamingThem) {
  Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond());
  EXPECT_NO_THROW(thmc::validate_state(s));
  EXPECT_NO_THROW(thmc::validate_state(Full::State{}));

  Full::State t = s;
  t.bond_shear_force.y = kNaN;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond_shear_force.y", "N (must be finite)");
  t = s;
  t.normal.z = HUGE_VAL;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.normal.z", "must be finite");
  t = s;
  t.bond_normal_force = -kNaN;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond_normal_force", "N (must be finite)");
  t = s;
  t.bond.rolling_stiffness = kNaN;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond.rolling_stiffness");
  t = s;
  t.particle_twisting_moment = -HUGE_VAL;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.particle_twisting_moment");
  t = s;
  t.bond_rolling_moment.x = kNaN;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond_rolling_moment.x");

  thmc::ContactModel<float, thmc::feature::all>::State fs{};
  fs.bond_youngs_modulus = std::numeric_limits<float>::quiet_NaN();
  thmc_test::expect_invalid([&] { thmc::validate_state(fs); }, "state.bond_youngs_modulus");
}

// Inside its unit's physical range (thmc::unit_ranges, docs/physics.md section 17) every state
// field is accepted, beyond it refused naming the field, the component and the bound; the normal
// must be a unit vector or zero. The bounds here are written out from the docs' table.
TEST(ValidateState, RefusesFieldsOutsideTheirPhysicalRange) {
  const Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond());
  Full::State t = s;
  t.bond_shear_force.z = -1e12;  // the bound itself (N)
  t.bond.normal_stiffness = 1e-14;  // the floor (N/m)
  t.bond.rolling_stiffness = 0;     // zero is always allowed
  t.gap = 1e4;                      // m
  EXPECT_NO_THROW(thmc::validate_state(t));
  t = s;
  t.bond_shear_force.z = -2e12;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond_shear_force.z",
                            "must be at most 1e+12 N in magnitude");
  t = s;
  t.bond.normal_stiffness = 1e-300;  // a stiffness that divides an energy to infinity
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond.normal_stiffness",
                            "0 or at least 1e-14 N/m");
  t = s;
  t.bond.bond_radius = 1e306;
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond.bond_radius", "at most 10000 m");
  t = s;
  t.normal = {0.6, 0.8, 1e-3};  // |n|^2 - 1 = 1e-6: a unit vector to rounding
  EXPECT_NO_THROW(thmc::validate_state(t));
  t.normal = {1.3906711615669959e-309, -6.9244587767109532e+274, 0};  // a fuzz finding: finite, not unit
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.normal |n|", "must be a unit vector");
  t.normal = {0, 0, 0};  // a fresh contact
  EXPECT_NO_THROW(thmc::validate_state(t));

  thmc::ContactModel<float, thmc::feature::all>::State fs{};
  fs.bond_youngs_modulus = 1e-5f;  // below the modulus floor, 1e-3 Pa
  thmc_test::expect_invalid([&] { thmc::validate_state(fs); }, "state.bond_youngs_modulus", "at least 0.001 Pa");
}

TEST(ValidateState, KinematicsTimeStepAndParametersHavePhysicalRangesToo) {
  using thmc_test::expect_invalid;
  const Full::Parameters p{};
  const Full::State s{};
  thmc::PairKinematics<double> k{};
  k.position_j = {2e-4, 0, 0};
  k.radius_i = k.radius_j = 1e-4;
  EXPECT_NO_THROW(thmc::checked_step<Full>(p, s, k, 1e-8, 0));
  auto bad = k;
  bad.velocity_j.x = 2e4;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, bad, 1e-8, 0); }, "kinematics.velocity_j.x",
                 "at most 10000 m/s in magnitude");
  bad = k;
  bad.angular_velocity_i.y = -1e11;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, bad, 1e-8, 0); }, "kinematics.angular_velocity_i.y",
                 "at most 1e+10 rad/s");
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 10.0, 0); }, "dt", "at most 1 s");
  auto bad_p = p;
  bad_p.particle.youngs_modulus = 7e13;  // 70 TPa: GPa typed as MPa twice over
  expect_invalid([&] { thmc::validate(bad_p); }, "particle.youngs_modulus", "at most 1e+13 Pa");
  bad_p = p;
  bad_p.particle.stiffness_ratio = 1e-310;  // a fuzz finding of the past: K_sp = K_np / xi overflows
  expect_invalid([&] { thmc::validate(bad_p); }, "particle.stiffness_ratio", "0 or at least 1e-06");
}

// docs/physics.md section 17 gives the physical ranges as a table; it must be thmc::unit_ranges.
TEST(ValidateState, TheDocsTableIsTheLibrarysTable) {
  std::ifstream docs(THMC_DOCS_DIR "/physics.md");
  ASSERT_TRUE(docs) << THMC_DOCS_DIR "/physics.md";
  const std::string text((std::istreambuf_iterator<char>(docs)), std::istreambuf_iterator<char>());
  std::size_t rows = 0;
  for (const thmc::UnitRange& r : thmc::unit_ranges) {
    const std::string unit = r.unit[0] ? std::string("`") + r.unit + "`" : std::string("(none)");
    const std::string row = "| " + unit + " | " + thmc::shortest_decimal(r.limit) + " | " +
                            thmc::shortest_decimal(r.floor) + " | " + r.basis + " |\n";
    EXPECT_NE(text.find(row), std::string::npos) << "docs/physics.md lacks the row\n" << row;
    ++rows;
  }
  const std::size_t table = text.find("| unit | limit | floor |");
  ASSERT_NE(table, std::string::npos);
  std::size_t lines = 0;  // the docs' rows after the header and its rule
  for (std::size_t at = text.find('\n', text.find('\n', table) + 1) + 1; text.compare(at, 2, "| ") == 0;
       at = text.find('\n', at) + 1)
    ++lines;
  EXPECT_EQ(lines, rows);
}

TEST(ValidateState, RejectsOutOfRangeCodes) {
  const Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond());
  Full::State t = s;
  const std::uint8_t seven = 7;
  static_assert(sizeof t.bond_status == sizeof seven, "BondStatus is one byte");
  std::memcpy(static_cast<void*>(&t.bond_status), &seven, sizeof seven);
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.bond_status", "must be a code from 0 to 2");
  t = s;
  const thmc::Code three = 3, four = 4, all_ones = 255;  // 255: a -1 written as a signed byte
  static_assert(sizeof t.failure_side == sizeof(thmc::Code), "FailureSide is one byte (thmc::Code)");
  static_assert(sizeof t.failure_term == sizeof(thmc::Code), "FailureTerm is one byte (thmc::Code)");
  std::memcpy(static_cast<void*>(&t.failure_side), &three, sizeof three);
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.failure_side", "must be a code from 0 to 1");
  t = s;
  std::memcpy(static_cast<void*>(&t.failure_side), &all_ones, sizeof all_ones);
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.failure_side", "must be a code from 0 to 1");
  t = s;
  std::memcpy(static_cast<void*>(&t.failure_term), &four, sizeof four);
  thmc_test::expect_invalid([&] { thmc::validate_state(t); }, "state.failure_term", "must be a code from 0 to 3");
  // The last valid codes pass.
  t = s;
  t.bond_status = thmc::BondStatus::broken;
  t.failure_side = thmc::FailureSide::compression;
  t.failure_term = thmc::FailureTerm::twisting;
  EXPECT_NO_THROW(thmc::validate_state(t));
}

// ---- pairs a host skips while they are apart ----

// Two hosts drive the same pair with the same prescribed motion: a pair turning about z that
// touches, parts, stays apart for many steps and touches again. One steps it every step; the other
// skips it while it is apart with no intact bond and was not touching at its last step (as the
// reference DEM and the LAMMPS pair do). Their forces and states are the same to the bit at every
// step, a bond that breaks while apart included: the step after which a pair is idle leaves
// nothing in its state that the next step reads (docs/physics.md section 11).
template <class Model>
void expect_skipping_changes_nothing(const typename Model::State& start, const char* label) {
  const thmc::ContactParameters<double> p{};
  const double ri = 1e-4, rj = 0.8e-4, dt = 1e-8, period = 400 * dt, spin = 2e3;  // rad/s about z
  typename Model::State every = start, skipping = start;
  bool was_touching = true;
  int skipped = 0, touches = 0, broke = 0;
  for (int n = 1; n <= 1600; ++n) {
    const double t = n * dt, angle = spin * t;
    const V axis{std::cos(angle), std::sin(angle), 0.0};
    // centre distance: r_i + r_j - 1e-7 m at the start, apart by up to 3e-7 m half a period later
    const double d = ri + rj + 1e-7 - 2e-7 * std::cos(2 * kPi * t / period);
    thmc::PairKinematics<double> k = thmc_test::pair_at(ri, rj, d, axis);
    const V tangent{-std::sin(angle), std::cos(angle), 0.0};
    k.velocity_j = tangent * (spin * d) + axis * (2e-7 * 2 * kPi / period * std::sin(2 * kPi * t / period));
    k.angular_velocity_i = {3.0, -2.0, spin};
    k.angular_velocity_j = {-1.0, 4.0, spin + 5.0};
    const bool touching = thmc::surface_gap(k.position_i, k.position_j, ri, rj) < 0;
    const auto a = Model::step(p, every, k, dt, n);
    broke += thmc::bond_event<Model>(every, a.state).broke ? 1 : 0;
    every = a.state;
    if (!Model::bonded(skipping) && !touching && !was_touching) {
      ++skipped;
      EXPECT_EQ(thmc::norm(a.forces.force_i), 0.0) << label << ", step " << n;
    } else {
      const auto b = Model::step(p, skipping, k, dt, n);
      skipping = b.state;
      EXPECT_EQ(std::memcmp(&a.forces, &b.forces, sizeof a.forces), 0) << label << ", step " << n;
    }
    touches += touching && !was_touching ? 1 : 0;
    was_touching = touching;
    EXPECT_EQ(std::memcmp(&every, &skipping, sizeof every), 0) << label << ", state after step " << n;
  }
  EXPECT_GE(touches, 3) << label;    // it touched again after being apart, more than once
  EXPECT_GE(skipped, 300) << label;  // and was skipped for many steps in between
  EXPECT_EQ(broke, Model::bonded(start) ? 1 : 0) << label;
  std::printf("%s: %d steps skipped, %d new touches, %d bonds broke\n", label, skipped, touches, broke);
}

TEST(IdlePairs, SkippingAPairWhileItIsApartChangesNothing) {
  expect_skipping_changes_nothing<ParticleOnly>(ParticleOnly::State{}, "particle only");
  expect_skipping_changes_nothing<Full>(Full::State{}, "full, no bond");
  // A weak bond that breaks in tension as the pair first parts.
  expect_skipping_changes_nothing<Full>(Full::create_bond(Full::State{}, thmc_test::test_bond(2e5, 1e-4, 0.01)),
                                        "full, a bond that breaks");
}

// ---- checked_step ----

TEST(CheckedStep, ValidInputGivesTheKernelsResult) {
  const auto p = thmc::ContactParameters<double>{};
  const Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond());
  auto k = thmc_test::pair_at(1e-4, 2e-4, 3e-4 - 1e-7, V{0, 0.6, 0.8});
  k.velocity_i = {1e-3, 0, 0};
  k.angular_velocity_j = {0, 0, 10};
  const auto a = thmc::checked_step<Full>(p, s, k, 1e-8, 4);
  const auto b = Full::step(p, s, k, 1e-8, 4);
  EXPECT_EQ(std::memcmp(&a.forces, &b.forces, sizeof a.forces), 0);
  EXPECT_EQ(a.state.bond_normal_force, b.state.bond_normal_force);
  EXPECT_NO_THROW(thmc::checked_step<Full>(p, s, k, 0.0, 0));  // dt = 0 is allowed
}

TEST(CheckedStep, RejectsBadInputNamingTheParameter) {
  using thmc_test::expect_invalid;
  const auto p = thmc::ContactParameters<double>{};
  const Full::State s = Full::create_bond(Full::State{}, thmc_test::test_bond());
  const auto good = thmc_test::pair_at(1e-4, 1e-4, 2e-4 - 1e-7);

  auto k = good;
  k.position_j = k.position_i;  // coincident centres
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 1e-8, 0); }, "centre distance |position_j - position_i|",
                 "must be > 0");
  k = good;
  k.radius_i = -1e-4;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 1e-8, 0); }, "kinematics.radius_i", "must be > 0");
  k = good;
  k.radius_j = 0.0;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 1e-8, 0); }, "kinematics.radius_j", "must be > 0");
  k = good;
  k.velocity_i.y = kNaN;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 1e-8, 0); }, "kinematics.velocity_i.y", "m/s (must be finite)");
  k = good;
  k.angular_velocity_j.z = HUGE_VAL;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 1e-8, 0); }, "kinematics.angular_velocity_j.z",
                 "rad/s (must be finite)");
  k = good;
  k.position_i.x = kNaN;
  expect_invalid([&] { thmc::checked_step<Full>(p, s, k, 1e-8, 0); }, "kinematics.position_i.x", "must be finite");
  expect_invalid([&] { thmc::checked_step<Full>(p, s, good, -1e-8, 0); }, "dt", "s (must be >= 0)");
  expect_invalid([&] { thmc::checked_step<Full>(p, s, good, kNaN, 0); }, "dt", "must be finite");
  // Parameters and state are checked too.
  auto bad_p = p;
  bad_p.particle.friction = -1;
  expect_invalid([&] { thmc::checked_step<Full>(bad_p, s, good, 1e-8, 0); }, "particle.friction", "must be >= 0");
  Full::State bad_s = s;
  bad_s.particle_shear_force.x = kNaN;
  expect_invalid([&] { thmc::checked_step<Full>(p, bad_s, good, 1e-8, 0); }, "state.particle_shear_force.x");
}

}  // namespace
