#include <thmc/bond/law.hpp>
#include <thmc/contact/timestep.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/verlet_pair.hpp"

namespace {

using Pair = thmc_test::VerletPair<thmc::feature::full>;
constexpr double kDensity = 2650;  // quartz, kg/m^3

// A bonded pair with a stiff bond: strengths large enough that the bond never breaks here.
Pair stiff_pair(double kn, double kr, double gap) {
  Pair p;
  p.set_spheres(1e-4, 1e-4, kDensity);
  p.k.position_i = {0, 0, 0};
  p.k.position_j = {2e-4 + gap, 0, 0};
  p.state = Pair::Model::create_bond(Pair::Model::State{}, {kn, kr, 1e12, 1e12, 9e-5});
  return p;
}

TEST(TimeStep, BondedPairOscillatesAtTheAnalyticFrequency) {
  const double kn = 2e5, gap = 1e-6;
  Pair p = stiff_pair(kn, 1e-4, gap);
  const double mu = p.mass_i * p.mass_j / (p.mass_i + p.mass_j), omega = std::sqrt(kn / mu);
  const double dt = 0.02 / omega;  // 314 steps per period
  p.k.velocity_j = {1e-4, 0, 0};   // axial: only the normal mode
  p.evaluate(0.0);
  // Count upward zero crossings of the extension over many periods.
  double previous = 0, first = -1, last = -1;
  int crossings = 0;
  for (int s = 1; s <= 200000; ++s) {
    p.advance(dt);
    const double extension = p.k.position_j.x - p.k.position_i.x - 2e-4 - gap;
    if (previous < 0 && extension >= 0) {
      const double t = (s - extension / (extension - previous)) * dt;  // linear interpolation
      if (first < 0) first = t; else last = t;
      ++crossings;
    }
    previous = extension;
  }
  ASSERT_GT(crossings, 100);
  const double measured = 2 * 3.14159265358979323846 * (crossings - 1) / (last - first);
  // Leapfrog's own frequency: sin(w_h dt / 2) = w dt / 2 (exact for a linear spring).
  const double discrete = 2 / dt * std::asin(omega * dt / 2);
  EXPECT_NEAR(measured, discrete, 1e-6 * omega);
  EXPECT_NEAR(measured, omega, 1e-4 * omega);
}

// Largest |velocity| seen over n steps at dt = factor * estimate, starting from a random-ish
// excitation of every degree of freedom.
double max_speed(double kn, double kr, double gap, double factor, int steps, double* estimate_out = nullptr) {
  Pair p = stiff_pair(kn, kr, gap);
  const double estimate = p.critical_time_step();
  if (estimate_out) *estimate_out = estimate;
  const double dt = factor * estimate;
  p.k.velocity_i = {1e-6, -2e-6, 1.5e-6};
  p.k.velocity_j = {-0.5e-6, 1e-6, 0.7e-6};
  p.k.angular_velocity_i = {0.03, -0.01, 0.02};
  p.k.angular_velocity_j = {-0.02, 0.015, 0.01};
  p.evaluate(0.0);
  double vmax = 0;
  for (int s = 0; s < steps; ++s) {
    p.advance(dt);
    vmax = std::fmax(vmax, std::sqrt(2 * p.kinetic_energy() / p.mass_i));
    if (!(vmax < 1e6)) return HUGE_VAL;
  }
  return vmax;
}

TEST(TimeStep, StiffBondStaysBoundedAtNinetyPercentOfTheEstimate) {
  // E_b = 10 GPa, slenderness m = 1e-8, w = 1.8e-4 m: K_nb / (E w) ~ 30.5 (log growth of the
  // docs/physics.md section 4 table), K_rb / (E w^3) ~ 0.19.
  const double E = 1e10, w = 1.8e-4;
  const double kn = 30.5 * E * w, kr = 0.19 * E * w * w * w;
  const double gap = 1e-8 * w;
  double estimate = 0;
  const double v0 = max_speed(kn, kr, gap, 0.9, 1000, &estimate);
  const double v1 = max_speed(kn, kr, gap, 0.9, 1000000);
  EXPECT_TRUE(std::isfinite(v1));
  EXPECT_LT(v1, 2 * v0);  // bounded: no growth over 1e6 steps
  // Locate the instability threshold (bisection on the step factor, 20000 steps per trial).
  double lo = 0.9, hi = 3.0;
  ASSERT_GT(max_speed(kn, kr, gap, hi, 20000), 10 * v0);
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (max_speed(kn, kr, gap, mid, 20000) < 10 * v0 ? lo : hi) = mid;
  }
  std::printf("[ measured ] critical dt estimate %.4g s; instability at %.7f x estimate\n", estimate, hi);
  EXPECT_GE(hi, 1.0);    // the estimate is safe
  EXPECT_LE(hi, 1.001);  // and the exact step of the pair
}

TEST(TimeStep, ParticleBoundForOneContactBetweenEqualSpheresAddsShearAndRolling) {
  const thmc::ContactStiffness<double> k{3e5, 1e5, 2e-4, 1.5e-4};
  const thmc::BodyInertia<double> body{1e-8, 4e-17, 1e-4};
  thmc::ParticleTimeStepBound<double> bound;
  bound.add(k, body, body);
  // One contact, equal spheres: the Gershgorin row sum is twice the largest of the three block
  // terms, shear and rolling added; the pair's own estimate takes the larger of the two.
  const double g2 = 1 / body.mass + body.lever * body.lever / body.inertia;
  const double row = 2 * std::fmax(k.normal / body.mass, std::fmax(k.shear * g2 + k.rolling / body.inertia,
                                                                     k.twisting / body.inertia));
  EXPECT_NEAR(bound.critical_time_step(), 2 / std::sqrt(row), 1e-14 * bound.critical_time_step());
  const double pair = 2 / std::sqrt(2 * std::fmax(k.normal / body.mass, std::fmax(k.shear * g2, k.rolling / body.inertia)));
  EXPECT_NEAR(thmc::pair_critical_time_step(k, body, body), pair, 1e-14 * pair);
  EXPECT_LT(bound.critical_time_step(), thmc::pair_critical_time_step(k, body, body));
  // More contacts: smaller step.
  const double one = bound.critical_time_step();
  bound.add(k, body, body);
  EXPECT_NEAR(bound.critical_time_step(), one / std::sqrt(2.0), 1e-14 * one);
  EXPECT_EQ(thmc::ParticleTimeStepBound<double>{}.critical_time_step(), HUGE_VAL);
  EXPECT_EQ(thmc::pair_critical_time_step(thmc::ContactStiffness<double>{}, body, body), HUGE_VAL);
}

}  // namespace
