// The Hertz-Mindlin particle part (docs/physics.md section 13) against the textbook formulas,
// written here independently of the library:
//   E* = E / (2 (1 - nu^2)),  G* = E / (4 (2 - nu)(1 + nu)),  R* = r_i r_j / (r_i + r_j)
//   F_n = 4/3 E* sqrt(R*) delta^1.5,  k_n = dF_n/d delta,  k_t = 8 G* sqrt(R* delta),
// the tangential force capped by mu F_n, and the parameter checks naming the field.
#include <thmc/host.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "support/expect_invalid.hpp"

namespace {

using V = thmc::Vec3<double>;
using HM = thmc::ContactLaw<double, thmc::HertzMindlinParticle<double, false, false>>;
using HMFull = thmc::ContactLaw<double, thmc::HertzMindlinParticle<double, true, true>>;

// ---- independent reference formulas ----
double effective_modulus(double E, double nu) { return E / (2.0 * (1.0 - nu * nu)); }
double effective_shear_modulus(double E, double nu) { return E / (4.0 * (2.0 - nu) * (1.0 + nu)); }
double reduced_radius(double ri, double rj) { return ri * rj / (ri + rj); }
double hertz_force(double E, double nu, double ri, double rj, double delta) {
  return 4.0 / 3.0 * effective_modulus(E, nu) * std::pow(reduced_radius(ri, rj), 0.5) * std::pow(delta, 1.5);
}
long double hertz_force_ld(long double Es, long double Rs, long double delta) {
  return 4.0L / 3.0L * Es * std::pow(Rs, 0.5L) * std::pow(delta, 1.5L);
}

std::vector<double> log_grid(double lo, double hi, int n) {
  std::vector<double> g;
  for (int k = 0; k < n; ++k) g.push_back(lo * std::pow(hi / lo, k / double(n - 1)));
  return g;
}

/// i at the origin, j on +z at centre distance d (so |x_j - x_i| is d exactly).
thmc::PairKinematics<double> pair_on_z(double ri, double rj, double d) {
  thmc::PairKinematics<double> k{};
  k.position_j = {0, 0, d};
  k.radius_i = ri;
  k.radius_j = rj;
  return k;
}

struct Case {
  double ri, rj, delta;
};

/// Radii 1e-5 .. 1e-1 m (the larger sphere), ratios 1 .. 10, overlaps 1e-9 .. 1e-2 R*.
std::vector<Case> cases() {
  std::vector<Case> out;
  for (double ri : log_grid(1e-5, 1e-2, 7))
    for (double ratio : {1.0, 1.7, 3.0, 10.0})
      for (double rel : log_grid(1e-9, 1e-2, 8)) {
        const double rj = ri * ratio;
        const double d = (ri + rj) - rel * reduced_radius(ri, rj);
        // The overlap the law sees: (r_i + r_j) - |x_j - x_i|, exact here (Sterbenz), so the
        // reference and the law use the same delta.
        out.push_back({ri, rj, (ri + rj) - std::sqrt(d * d)});
      }
  return out;
}

HM::Parameters quartz() {
  HM::Parameters p{};
  p.particle.youngs_modulus = 7e10;
  p.particle.poisson_ratio = 0.25;
  p.particle.friction = 0.3;
  return p;
}

TEST(HertzMindlin, NormalForceIsHertzOverRadiiRatiosAndOverlaps) {
  const auto p = quartz();
  const double E = p.particle.youngs_modulus, nu = p.particle.poisson_ratio;
  double worst = 0;
  for (const Case& c : cases()) {
    ASSERT_GT(c.delta, 0.0);
    const auto k = pair_on_z(c.ri, c.rj, (c.ri + c.rj) - c.delta);
    const auto r = HM::step(p, HM::State{}, k, 0.0, 0);
    const double expected = hertz_force(E, nu, c.ri, c.rj, c.delta);
    // The force on i points away from j (-z), magnitude F_n; no tangential part.
    const double got = -r.forces.force_i.z;
    const double rel = std::fabs(got - expected) / expected;
    worst = std::fmax(worst, rel);
    EXPECT_LE(rel, 1e-12) << "r_i=" << c.ri << " r_j=" << c.rj << " delta=" << c.delta << " got " << got
                          << " expected " << expected;
    EXPECT_EQ(r.forces.force_i.x, 0.0);
    EXPECT_EQ(r.forces.force_i.y, 0.0);
    EXPECT_EQ(r.forces.bond_force_i.z, 0.0);  // no bond part
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", worst);
  RecordProperty("worst_relative_error", text);
}

TEST(HertzMindlin, ForceVanishesWhenApartAndScalesWithTheThreeHalvesPower) {
  const auto p = quartz();
  const double r = 1e-3;
  auto apart = HM::step(p, HM::State{}, pair_on_z(r, r, 2 * r + 1e-9), 0.0, 0);
  EXPECT_EQ(thmc::norm(apart.forces.force_i), 0.0);
  auto touching = HM::step(p, HM::State{}, pair_on_z(r, r, 2 * r), 0.0, 0);  // g = 0: not in contact
  EXPECT_EQ(thmc::norm(touching.forces.force_i), 0.0);
  // Doubling the overlap multiplies the force by 2^1.5 (a linear law would give 2).
  const double d1 = 1e-6, d2 = 2e-6;
  const double f1 = -HM::step(p, HM::State{}, pair_on_z(r, r, 2 * r - d1), 0.0, 0).forces.force_i.z;
  const double f2 = -HM::step(p, HM::State{}, pair_on_z(r, r, 2 * r - d2), 0.0, 0).forces.force_i.z;
  const double delta1 = 2 * r - (2 * r - d1), delta2 = 2 * r - (2 * r - d2);
  EXPECT_NEAR(f2 / f1, std::pow(delta2 / delta1, 1.5), 1e-12);
}

TEST(HertzMindlin, PlaneRadiusGivesTheSphereOnPlaneLimit) {
  // R* -> r for a plane partner; Hertz on a plane: F = 4/3 E* sqrt(r) delta^1.5.
  const auto p = quartz();
  const double r = 2e-3, delta = 3e-7;
  const auto f = thmc::plane_contact_frame<double>({0, 0, r - delta}, {}, {}, r, {0, 0, 0}, {0, 0, 1}, {});
  const auto out = HM::step(p, HM::State{}, f, r, HM::plane_radius(r), 0.0, 0);
  const double seen = r - (r - delta);  // the overlap in the frame, exact
  const double expected = 4.0 / 3.0 * effective_modulus(p.particle.youngs_modulus, p.particle.poisson_ratio) *
                          std::sqrt(r) * std::pow(seen, 1.5);
  // the force on the sphere points away from the plane: +z
  EXPECT_NEAR(out.forces.force_i.z, expected, 1e-12 * expected);
}

TEST(HertzMindlin, TangentNormalStiffnessIsTheDerivativeOfTheForce) {
  // Central difference of the reference force in long double with h = 1e-4 delta: truncation
  // F''' h^2 / 6 relative to F' is (1/24)(h/delta)^2 = 4.2e-10; rounding ~ eps_ld delta / h ~ 1e-15.
  // The stiffness is computed in double (a few ulp). Tolerance 1e-8.
  const auto p = quartz();
  const long double Es = effective_modulus(p.particle.youngs_modulus, p.particle.poisson_ratio);
  for (const Case& c : cases()) {
    const long double Rs = static_cast<long double>(c.ri) * c.rj / (static_cast<long double>(c.ri) + c.rj);
    const long double d = c.delta, h = 1e-4L * d;
    const long double fd = (hertz_force_ld(Es, Rs, d + h) - hertz_force_ld(Es, Rs, d - h)) / (2 * h);
    const auto k = HM::stiffness(p, HM::State{}, c.ri, c.rj, -c.delta);
    EXPECT_NEAR(k.normal, static_cast<double>(fd), 1e-8 * static_cast<double>(fd))
        << "r_i=" << c.ri << " r_j=" << c.rj << " delta=" << c.delta;
    // Separated: no stiffness at all.
    const auto k0 = HM::stiffness(p, HM::State{}, c.ri, c.rj, c.delta);
    EXPECT_EQ(k0.normal, 0.0);
    EXPECT_EQ(k0.shear, 0.0);
  }
}

TEST(HertzMindlin, TangentialStiffnessIsMindlinNoSlip) {
  // k_t = 8 G* sqrt(R* delta), from Model::stiffness and from the first incremental step
  // F_t = -k_t v_t dt (below the Coulomb cap).
  const auto p = quartz();
  const double E = p.particle.youngs_modulus, nu = p.particle.poisson_ratio;
  for (const Case& c : cases()) {
    const double kt = 8.0 * effective_shear_modulus(E, nu) * std::sqrt(reduced_radius(c.ri, c.rj) * c.delta);
    const auto k = HM::stiffness(p, HM::State{}, c.ri, c.rj, -c.delta);
    EXPECT_NEAR(k.shear, kt, 1e-12 * kt) << "r_i=" << c.ri << " r_j=" << c.rj << " delta=" << c.delta;

    auto kin = pair_on_z(c.ri, c.rj, (c.ri + c.rj) - c.delta);
    const double v = 1e-3;
    kin.velocity_i = {v, 0, 0};
    const double fn = hertz_force(E, nu, c.ri, c.rj, c.delta);
    const double dt = 1e-3 * p.particle.friction * fn / (kt * v);  // one step uses 0.1 % of the cap
    const auto r = HM::step(p, HM::State{}, kin, dt, 0);
    EXPECT_NEAR(r.state.particle_shear_force.x, -kt * v * dt, 1e-12 * kt * v * dt);
    EXPECT_EQ(r.state.particle_shear_force.y, 0.0);
  }
}

TEST(HertzMindlin, RollingAndTwistingStiffnessesUseTheHertzTangents) {
  // K_r = 0.25 k_n R_c^2, K_t = 0.5 k_t R_c^2 with R_c = beta 2 R* (header comment, Table 2).
  HMFull::Parameters p{};
  p.particle.youngs_modulus = 5e10;
  p.particle.poisson_ratio = 0.2;
  p.particle.rolling_coefficient = 0.3;
  const double ri = 1e-3, rj = 2.5e-3, delta = 1e-6;
  const double Rs = reduced_radius(ri, rj), a = std::sqrt(Rs * delta), Rc = 0.3 * 2 * Rs;
  const double kn = 2 * effective_modulus(5e10, 0.2) * a, kt = 8 * effective_shear_modulus(5e10, 0.2) * a;
  const auto k = HMFull::stiffness(p, HMFull::State{}, ri, rj, -delta);
  EXPECT_NEAR(k.rolling, 0.25 * kn * Rc * Rc, 1e-12 * 0.25 * kn * Rc * Rc);
  EXPECT_NEAR(k.twisting, 0.5 * kt * Rc * Rc, 1e-12 * 0.5 * kt * Rc * Rc);
}

TEST(HertzMindlin, TangentialForceSaturatesAtCoulombUnderSteadySliding) {
  const auto p = quartz();
  const double E = p.particle.youngs_modulus, nu = p.particle.poisson_ratio, mu = p.particle.friction;
  for (double ratio : {1.0, 4.0}) {
    const double ri = 5e-4, rj = ratio * ri;
    const double d = (ri + rj) - 1e-6;
    const double delta = (ri + rj) - d;
    auto kin = pair_on_z(ri, rj, d);
    const V slip{0.6, -0.8, 0};  // unit direction, |v_t| = 0.05 m/s
    kin.velocity_i = slip * 0.05;
    const double fn = hertz_force(E, nu, ri, rj, delta);
    const double kt = 8.0 * effective_shear_modulus(E, nu) * std::sqrt(reduced_radius(ri, rj) * delta);
    const double dt = mu * fn / (kt * 0.05) / 100;  // the spring reaches the cap after 100 steps
    HM::StepResult r{};
    // Growing: after n < 100 steps the spring holds n k_t v dt.
    for (int i = 0; i < 40; ++i) r = HM::step(p, r.state, kin, dt, i);
    EXPECT_NEAR(thmc::norm(r.state.particle_shear_force), 40 * kt * 0.05 * dt, 1e-10 * 40 * kt * 0.05 * dt);
    EXPECT_LT(thmc::norm(r.state.particle_shear_force), mu * fn);
    // Sliding: capped at mu F_n, opposing the slip of i.
    for (int i = 40; i < 1000; ++i) r = HM::step(p, r.state, kin, dt, i);
    const V ft = r.state.particle_shear_force;
    EXPECT_NEAR(thmc::norm(ft), mu * fn, 1e-12 * mu * fn) << "ratio " << ratio;
    EXPECT_NEAR(ft.x, -0.6 * mu * fn, 1e-12 * mu * fn);
    EXPECT_NEAR(ft.y, 0.8 * mu * fn, 1e-12 * mu * fn);
    EXPECT_NEAR(r.forces.force_i.z, -fn, 1e-12 * fn);
    EXPECT_NEAR(r.forces.force_i.x, ft.x, 1e-12 * mu * fn);
    // Reversing the slip unloads the spring elastically first (no jump to the opposite cap).
    kin.velocity_i = slip * -0.05;
    r = HM::step(p, r.state, kin, dt, 1000);
    EXPECT_NEAR(thmc::norm(r.state.particle_shear_force), mu * fn - kt * 0.05 * dt, 1e-9 * mu * fn);
  }
}

TEST(HertzMindlin, ParameterValidationNamesTheField) {
  using thmc_test::expect_invalid;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  thmc::validate(HM::Parameters{});  // the defaults are valid
  thmc::HertzMindlinParameters<double> ok{};
  ok.poisson_ratio = 0.5;  // the closed end of (-1, 0.5]
  thmc::validate(ok);
  ok.poisson_ratio = -0.999;
  thmc::validate(ok);

  auto with = [](auto edit) {
    thmc::HertzMindlinParameters<double> p{};
    edit(p);
    return p;
  };
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.poisson_ratio = 0.6; })); }, "particle.poisson_ratio",
                 "must be in (-1, 0.5]");
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.poisson_ratio = -1.0; })); }, "particle.poisson_ratio",
                 "must be in (-1, 0.5]");
  expect_invalid([&] { thmc::validate(with([&](auto& p) { p.poisson_ratio = nan; })); }, "particle.poisson_ratio",
                 "must be finite");
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.youngs_modulus = 0.0; })); }, "particle.youngs_modulus",
                 "must be > 0");
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.youngs_modulus = -7e10; })); },
                 "particle.youngs_modulus", "Pa");
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.friction = -0.1; })); }, "particle.friction",
                 "must be >= 0");
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.rolling_coefficient = 1.5; })); },
                 "particle.rolling_coefficient", "must be in (0, 1]");
  expect_invalid([&] { thmc::validate(with([](auto& p) { p.crushing_coefficient = -1.0; })); },
                 "particle.crushing_coefficient", "must be >= 0");
  // Through the composed parameters of the law.
  HM::Parameters law{};
  law.particle.poisson_ratio = 0.7;
  expect_invalid([&] { thmc::validate(law); }, "particle.poisson_ratio");
}

}  // namespace
