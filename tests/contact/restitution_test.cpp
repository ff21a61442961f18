// Chung & Ooi (2011) test 3: normal impact of a sphere on a wall at a prescribed coefficient of
// restitution, with the damping part (thmc/contact/damping.hpp) on both grain laws, integrated by
// this test's own leapfrog (positions x_n, velocities v_(n-1/2), dt = t_c / 1000 of the undamped
// impact; tests/contact/impact_test.cpp uses t_c / 200 for the elastic ones). The restitution
// asked for is turned into a dashpot by the library (damping_coefficient(e)); the test measures
// e = v_out / v_in, the normal rebound
// speed over the impact speed, and requires it to be e for every impact speed from 0.1 to 10 m/s
// (the dashpots are built to make e independent of it), for two materials and e from 0.2 to 0.95.
//
// Tolerance. The dashpot reads the velocity v_(n-1/2), half a step behind the spring's x_n, and a
// linear dashpot switches on with the full impact speed inside a step, so the leapfrog restitution
// carries a first-order, entry-phase dependent error: measured at dt = t_c / 200 up to 4.0e-3 in
// absolute e (linear, e = 0.2) and 1.3e-3 (Hertz), at dt = t_c / 1000 (used here) up to 3.7e-4
// and 2.6e-4, falling with dt (ConvergesWithTheStep). The bound |e_measured - e| <= 1e-3 keeps a
// factor 2.7 over the worst case; gamma 1 % off moves e by 3.8e-3 at e = 0.5 and 1.8e-3 at
// e = 0.8 (linear), and fails.
#include <thmc/host.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace {

namespace f = thmc::feature;
using V = thmc::Vec3<double>;
using Linear = thmc::ContactModel<double, f::damping>;
using Hertz = thmc::ContactModel<double, f::damping, thmc::HertzMindlinParticle>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRestitutionTol = 1e-3;
constexpr double kStepsPerContact = 1000;

struct Material {
  const char* name;
  double youngs_modulus, poisson_ratio, density;
};
// Alumina (Chung & Ooi's Table 1, as in impact_test.cpp) and a glass (docs/physics.md section 13).
constexpr Material kMaterials[] = {{"alumina", 3.8e11, 0.23, 4000.0}, {"glass", 4.8e10, 0.2, 2800.0}};

template <class Model>
typename Model::Parameters parameters(const Material& m, double restitution) {
  typename Model::Parameters p{};
  p.particle.youngs_modulus = m.youngs_modulus;
  if constexpr (std::is_same_v<Model, Hertz>) p.particle.poisson_ratio = m.poisson_ratio;
  p.particle.friction = 0.0;
  p.damping.normal_coefficient = Model::particle_part::damping_coefficient(restitution);
  thmc::validate(p);
  return p;
}

/// Undamped contact duration on the wall (s), for the step size.
template <class Model>
double undamped_duration(const Material& mat, double r, double mass, double v) {
  if constexpr (std::is_same_v<Model, Hertz>) {
    const double Es = mat.youngs_modulus / (2.0 * (1.0 - mat.poisson_ratio * mat.poisson_ratio));
    return 2.868265699195331 * std::pow(mass * mass / (r * Es * Es * v), 0.2);
  } else {
    return kPi * std::sqrt(mass / (2.0 * mat.youngs_modulus * 2.0 * r));  // k_n = 2 E_p (2 r) on a plane
  }
}

/// One impact on the plane z = 0 at speed v: the rebound speed over v.
template <class Model>
double measured_restitution(const typename Model::Parameters& p, const Material& mat, double r, double v,
                            double steps_per_contact, double phase = 0.3) {
  const double m = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  const double dt = undamped_duration<Model>(mat, r, m, v) / steps_per_contact;
  const thmc::PairMass<double> mass{m, std::numeric_limits<double>::infinity()};
  V x{0, 0, r + (7 + phase) * v * dt}, vel{0, 0, -v}, w{};
  typename Model::State s{};
  bool touched = false;
  for (int n = 0; n < 10000000; ++n) {
    const double gap = x.z - r;
    if (gap < 0) touched = true;
    if (touched && gap >= 0) return vel.z / v;  // v_(n-1/2): no force acts after the contact
    const auto frame = thmc::plane_contact_frame<double>(x, vel, w, r, {0, 0, 0}, {0, 0, 1}, {0, 0, 0});
    const auto res = Model::step(p, s, frame, r, Model::plane_radius(r), mass, dt, n);
    s = res.state;
    vel += res.forces.force_i * (dt / m);
    x += vel * dt;
  }
  ADD_FAILURE() << "no rebound";
  return 0;
}

template <class Model>
void test3(const char* part) {
  const double r = 0.01;
  for (const Material& mat : kMaterials) {
    for (double e : {0.2, 0.5, 0.8, 0.95}) {
      const auto p = parameters<Model>(mat, e);
      double worst = 0;
      for (double v : {0.1, 1.0, 3.9, 10.0}) {
        for (double phase : {0.0, 0.25, 0.5, 0.75}) {
          const double got = measured_restitution<Model>(p, mat, r, v, kStepsPerContact, phase);
          worst = std::fmax(worst, std::fabs(got - e));
          EXPECT_NEAR(got, e, kRestitutionTol) << part << " " << mat.name << " v = " << v << " phase " << phase;
        }
      }
      std::printf("  %-6s %-7s e asked %.2f: worst |e_measured - e| over 0.1-10 m/s %.2e (gamma_n %.6f)\n", part,
                  mat.name, e, worst, p.damping.normal_coefficient);
    }
  }
}

TEST(ChungOoiTest3, RestitutionLinear) { test3<Linear>("linear"); }
TEST(ChungOoiTest3, RestitutionHertz) { test3<Hertz>("hertz"); }

TEST(ChungOoiTest3, ConvergesWithTheStep) {
  // The residual is the leapfrog's: the worst error over entry phases falls by about 20 from
  // t_c / dt = 200 to 3200 (measured: 20.5 and 20.7; first order with a phase-dependent part); at
  // least 4 is required.
  const Material& mat = kMaterials[0];
  const auto pl = parameters<Linear>(mat, 0.5);
  const auto ph = parameters<Hertz>(mat, 0.5);
  const auto worst = [&](auto model_tag, const auto& p, double steps) {
    using Model = typename decltype(model_tag)::type;
    double w = 0;
    for (double phase : {0.0, 0.25, 0.5, 0.75})
      w = std::fmax(w, std::fabs(measured_restitution<Model>(p, mat, 0.01, 1.0, steps, phase) - 0.5));
    return w;
  };
  struct LinearTag { using type = Linear; };
  struct HertzTag { using type = Hertz; };
  const double l1 = worst(LinearTag{}, pl, 200), l2 = worst(LinearTag{}, pl, 3200);
  const double h1 = worst(HertzTag{}, ph, 200), h2 = worst(HertzTag{}, ph, 3200);
  std::printf("  worst |e error| at t_c/dt = 200 -> 3200: linear %.3e -> %.3e, hertz %.3e -> %.3e\n", l1, l2, h1, h2);
  EXPECT_GT(l1 / l2, 4.0);
  EXPECT_GT(h1 / h2, 4.0);
}

// The damped critical step (damped_step_factor), against the threshold this test's leapfrog finds:
// a sphere pressed onto the wall by a constant force F0 vibrates about its overlap F0 / k; the
// largest dt at which the vibration does not grow (bisection over dt; growth: 100 times the
// initial offset, or still above it after 19000 of 20000 steps: the transient of a lightly damped
// mode near w dt = 2 grows before it decays) must equal pair_critical_time_step(k,
// body, wall, ratio) to 1e-4 (measured: within 4e-6 for e = 0.3 .. 0.95).
template <class Model>
double measured_critical_step(const typename Model::Parameters& p, double r, double m, double f0, double guess) {
  const auto grows = [&](double dt) {
    // Start at rest 1e-9 m off the static overlap f0 / k (1e-6 m); growth: 10 times that offset.
    typename Model::State s{};
    const thmc::PairMass<double> mass{m, std::numeric_limits<double>::infinity()};
    const double static_overlap = 1e-6, offset = 1e-9;
    double z = r - (static_overlap - offset), vz = 0;
    for (int n = 0; n < 20000; ++n) {
      const auto frame = thmc::plane_contact_frame<double>({0, 0, z}, {0, 0, vz}, {0, 0, 0}, r, {0, 0, 0},
                                                           {0, 0, 1}, {0, 0, 0});
      const auto res = Model::step(p, s, frame, r, Model::plane_radius(r), mass, n ? dt : 0.0, n);
      s = res.state;
      vz += (res.forces.force_i.z - f0) * (dt / m);
      z += vz * dt;
      const double deviation = std::fabs((r - z) - static_overlap);
      if (deviation > 100 * offset || (n >= 19000 && deviation > offset)) return true;
    }
    return false;
  };
  double lo = 0.5 * guess, hi = 1.5 * guess;
  for (int k = 0; k < 40; ++k) (grows(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(DampedTimeStep, LeapfrogThresholdMatchesTheFactor) {
  const Material& mat = kMaterials[1];
  const double r = 0.01, m = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  for (double e : {0.3, 0.7, 0.95}) {
    const auto p = parameters<Linear>(mat, e);
    const double k = 2.0 * mat.youngs_modulus * 2.0 * r, f0 = k * 1e-6;  // static overlap 1 um
    const thmc::ContactStiffness<double> ks{k, 0, 0, 0};
    const double inf = std::numeric_limits<double>::infinity();
    const double predicted = thmc::pair_critical_time_step(ks, {m, 0.4 * m * r * r, r}, {inf, inf, 0.0},
                                                           Linear::damping_ratio(p));
    const double measured = measured_critical_step<Linear>(p, r, m, f0, predicted);
    std::printf("  linear e = %.2f: beta %.4f, damped step factor %.6f, leapfrog threshold / predicted %.6f\n", e,
                Linear::damping_ratio(p), thmc::damped_step_factor(Linear::damping_ratio(p)), measured / predicted);
    EXPECT_NEAR(measured / predicted, 1.0, 1e-4) << e;
    EXPECT_LT(thmc::damped_step_factor(Linear::damping_ratio(p)), 1.0);
  }
  EXPECT_EQ(thmc::damped_step_factor(0.0), 1.0);
}

TEST(ChungOoiTest3, RestitutionOneIsNoDashpot) {
  EXPECT_EQ(Linear::particle_part::damping_coefficient(1.0), 0.0);
  EXPECT_EQ(Hertz::particle_part::damping_coefficient(1.0), 0.0);
  EXPECT_THROW(Linear::particle_part::damping_coefficient(0.0), thmc::invalid_argument);
  EXPECT_THROW(Hertz::particle_part::damping_coefficient(0.001), thmc::invalid_argument);
  EXPECT_THROW(Linear::particle_part::damping_coefficient(1.5), thmc::invalid_argument);
}

}  // namespace
