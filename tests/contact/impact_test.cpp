// The DEM benchmark tests of Chung & Ooi (2011), "Benchmark tests for verifying discrete element
// modelling codes at particle impact level", Granular Matter 13: 643-656, integrated by this test's
// own leapfrog for both particle parts:
//   - thmc::ContactModel<double, 0>: the linear grains of Table 2 (LinearParticle, no rolling or
//     twisting), K_np = 2 E_p R with R = 2 r_i r_j / (r_i + r_j);
//   - thmc::ContactLaw<double, thmc::HertzMindlinParticle<double, false, false>>: Hertz normal,
//     Mindlin no-slip tangential spring.
// Test 1: elastic normal impact of two identical spheres. Test 2: elastic normal impact of a sphere
// with a plane wall of the same material. Test 4: oblique impact, a sphere hits the wall at
// incident angles where it slides throughout the contact. (Test 3, normal impact at a prescribed
// restitution, needs the damping part: tests/contact/restitution_test.cpp.)
//
// Leapfrog: positions x_n, velocities v_{n-1/2}; at step n the forces come from Model::step on x_n
// with v_{n-1/2} over dt (the springs are incremental), then v_{n+1/2} = v_{n-1/2} + F_n / m dt,
// w_{n+1/2} = w_{n-1/2} + T_n / I dt (I = 0.4 m r^2), x_{n+1} = x_n + v_{n+1/2} dt.
//
// Every analytic value below is written here from the textbook formulas, not taken from the library.
//
// Measurement and tolerances. The contact duration is the time between the two zero crossings of
// the gap, each found by linear interpolation between the samples x_n (exact in free flight, where
// the gap is linear in time). The contact force switches on and off with a kink (linear) or a
// delta^1.5 onset (Hertz), so a priori the leapfrog error on the duration is O(dt), dt / t_c = 5e-3
// at dt = t_c / 200, depending on where the crossing falls between samples. Measured, it is
// second order (ConvergesAtSecondOrder): for the linear spring it is exactly the leapfrog period
// error (w dt)^2 / 24 = 1.03e-5. The peaks are the largest sampled values, off by at most
// (w dt / 2)^2 / 2 = (pi / 400)^2 / 2 = 3.1e-5 at dt = t_c / 200 (sampling a smooth maximum).
// The tolerances are set from these bounds and the measured errors (printed by each test) with a
// margin, and stated at each check; they are far inside the required 1 % (t_c, F_max) and 0.5 %
// (delta_max).
#include <thmc/host.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using V = thmc::Vec3<double>;
using Linear = thmc::ContactModel<double, 0>;
using Hertz = thmc::ContactLaw<double, thmc::HertzMindlinParticle<double, false, false>>;

constexpr double kPi = 3.14159265358979323846;

// Alumina-like spheres (Chung & Ooi 2011, Table 1: aluminium oxide).
constexpr double kE = 3.8e11;     // Pa
constexpr double kNu = 0.23;      // -
constexpr double kRho = 4000.0;   // kg/m^3

/// t_c = C (m*^2 / (R* E*^2 v))^(1/5) for Hertz: C = 2 (15/16)^(2/5) * int_0^1 (1 - x^(5/2))^(-1/2) dx
/// = 2 (15/16)^(2/5) (2/5) B(2/5, 1/2), evaluated with mpmath at 30 digits:
///   /usr/bin/python3 -c "from mpmath import *; mp.dps=30; print(2*(mpf(15)/16)**(mpf(2)/5)*mpf(2)/5*beta(mpf(2)/5,mpf(1)/2))"
///   2.86826569919533138223670043084
constexpr double kHertzDurationConstant = 2.868265699195331382;

double sphere_mass(double r) { return kRho * 4.0 / 3.0 * kPi * r * r * r; }

/// The analytic peak values and duration of an elastic normal impact.
struct Analytic {
  double duration, peak_overlap, peak_force;
};

/// Hertz: m* delta'' = -4/3 E* sqrt(R*) delta^1.5 from delta' = v.
Analytic hertz_analytic(double reduced_mass, double reduced_radius, double v) {
  const double Es = kE / (2.0 * (1.0 - kNu * kNu));
  const double dmax = std::pow(15.0 * reduced_mass * v * v / (16.0 * Es * std::sqrt(reduced_radius)), 0.4);
  const double fmax = 4.0 / 3.0 * Es * std::sqrt(reduced_radius) * std::pow(dmax, 1.5);
  const double tc =
      kHertzDurationConstant * std::pow(reduced_mass * reduced_mass / (reduced_radius * Es * Es * v), 0.2);
  return {tc, dmax, fmax};
}

/// Linear spring k_n = 2 E_p R (Table 2; R = 2 r_i r_j / (r_i + r_j), r for identical spheres,
/// 2 r on a plane): half a period.
Analytic linear_analytic(double reduced_mass, double R, double v) {
  const double kn = 2.0 * kE * R;
  const double w = std::sqrt(kn / reduced_mass);
  return {kPi / w, v / w, kn * v / w};
}

Linear::Parameters linear_parameters(double friction) {
  Linear::Parameters p{};
  p.particle.youngs_modulus = kE;
  p.particle.friction = friction;
  return p;
}
Hertz::Parameters hertz_parameters(double friction) {
  Hertz::Parameters p{};
  p.particle.youngs_modulus = kE;
  p.particle.poisson_ratio = kNu;
  p.particle.friction = friction;
  return p;
}

/// What the test measures of one impact.
struct Measured {
  double entry_time = NAN, exit_time = NAN;  // s, interpolated zero crossings of the gap
  double peak_force = 0, peak_overlap = 0;   // largest sampled values
  V velocity_i{}, velocity_j{}, angular_velocity_i{};  // after the contact
  int contact_steps = 0;
  int capped_steps = 0;  // steps with |F_t| = mu F_n (gross sliding)
  bool separated = false;
  double duration() const { return exit_time - entry_time; }
};

/// Crossing time of a linear interpolation of the gap between samples (t0, g0 >= 0) and (t0 + dt, g1 < 0), or
/// the reverse.
double crossing(double t0, double dt, double g0, double g1) { return t0 + dt * g0 / (g0 - g1); }

/// Follows the gap sample by sample and records the interpolated entry and exit times in `out`.
class ContactClock {
 public:
  explicit ContactClock(double first_gap) : previous_gap_(first_gap) {}
  void sample(double t, double dt, double gap, Measured& out) {
    if (!in_contact_ && gap < 0) {
      in_contact_ = true;
      out.entry_time = crossing(t - dt, dt, previous_gap_, gap);
    } else if (in_contact_ && gap >= 0) {
      out.exit_time = crossing(t - dt, dt, previous_gap_, gap);
      out.separated = true;
    }
    previous_gap_ = gap;
  }

 private:
  double previous_gap_;
  bool in_contact_ = false;
};

/// Test 1: two identical spheres, i at the origin moving +x at v0, j moving -x at v0.
template <class Model>
Measured pair_impact(const typename Model::Parameters& p, double r, double v0, double dt, double phase = 0.3) {
  const double m = sphere_mass(r), I = 0.4 * m * r * r;
  V xi{0, 0, 0}, xj{2 * r + (7 + phase) * 2 * v0 * dt, 0, 0};  // first touch `phase` between samples
  V vi{v0, 0, 0}, vj{-v0, 0, 0}, wi{}, wj{};
  typename Model::State s{};
  Measured out;
  ContactClock clock(thmc::norm(xj - xi) - 2 * r);
  for (int n = 0; n < 1000000; ++n) {
    const V d = xj - xi;
    const double distance = thmc::norm(d);
    const double gap = distance - 2 * r;
    clock.sample(n * dt, dt, gap, out);
    const thmc::PairKinematics<double> kin{xi, xj, vi, vj, wi, wj, r, r};
    const auto res = Model::step(p, s, kin, dt, n);
    s = res.state;
    const V n_hat = d * (1.0 / distance);
    const double fn = -thmc::dot(res.forces.force_i, n_hat);  // compression > 0
    if (gap < 0) ++out.contact_steps;
    out.peak_force = std::max(out.peak_force, fn);
    out.peak_overlap = std::max(out.peak_overlap, -gap);
    vi += res.forces.force_i * (dt / m);
    vj -= res.forces.force_i * (dt / m);
    wi += res.forces.torque_i * (dt / I);
    wj += res.forces.torque_j * (dt / I);
    xi += vi * dt;
    xj += vj * dt;
    if (out.separated) break;  // v_{n+1/2} is the rebound velocity: no force from here on
  }
  out.velocity_i = vi;
  out.velocity_j = vj;
  out.angular_velocity_i = wi;
  return out;
}

/// Test 2 and the oblique test: a sphere above the plane z = 0 (normal +z) moving at (vt, 0, -vn).
template <class Model>
Measured wall_impact(const typename Model::Parameters& p, double r, double vt, double vn, double dt,
                     double phase = 0.3) {
  const double m = sphere_mass(r), I = 0.4 * m * r * r;
  const double mu = p.particle.friction;
  V x{0, 0, r + (7 + phase) * vn * dt}, v{vt, 0, -vn}, w{};
  typename Model::State s{};
  Measured out;
  ContactClock clock(x.z - r);
  for (int n = 0; n < 1000000; ++n) {
    const double gap = x.z - r;
    clock.sample(n * dt, dt, gap, out);
    const auto frame = thmc::plane_contact_frame<double>(x, v, w, r, {0, 0, 0}, {0, 0, 1}, {0, 0, 0});
    const auto res = Model::step(p, s, frame, r, Model::plane_radius(r), dt, n);
    s = res.state;
    const V f = res.forces.force_i;  // on the sphere; the normal force points +z
    if (gap < 0) {
      ++out.contact_steps;
      const double cap = mu * f.z;
      if (std::fabs(std::hypot(f.x, f.y) - cap) <= 1e-12 * cap) ++out.capped_steps;
    }
    out.peak_force = std::max(out.peak_force, f.z);
    out.peak_overlap = std::max(out.peak_overlap, -gap);
    v += f * (dt / m);
    w += res.forces.torque_i * (dt / I);
    x += v * dt;
    if (out.separated) break;
  }
  out.velocity_i = v;
  out.angular_velocity_i = w;
  return out;
}

double rel_error(double got, double expected) { return std::fabs(got - expected) / std::fabs(expected); }

void report(const char* part, const char* test, const char* quantity, double got, double expected, double dt) {
  std::printf("  %-7s %-8s %-13s simulated %.9e analytic %.9e rel.err %.2e dt %.3e\n", part, test, quantity, got,
              expected, rel_error(got, expected), dt);
}

// Tolerances of the normal impacts at dt = t_c / 200, set from the measurement over entry phases
// 0 .. 1 (the fraction of a step between the last free sample and the first touch) and from the
// leapfrog error of the linear oscillator, which is known in closed form: the discrete frequency
// satisfies sin(w_h dt / 2) = w dt / 2, so t_c is short by (w dt)^2 / 24 = 1.03e-5 relative, and a
// sampled peak of a sine misses by at most 1 - cos(w dt / 2) ~ (w dt)^2 / 8 = 3.1e-5. Measured
// worst cases (both parts, all phases): t_c 1.3e-5, F_max 3.4e-5, delta_max 3.1e-5, rebound speed
// 1.3e-6, falling as dt^2 (ConvergesAtSecondOrder). The bounds keep a factor ~3 over these: far
// inside the required 1 % / 0.5 %, and a wrong constant of 1e-4 in any formula fails.
constexpr double kDurationTol = 5e-5;
constexpr double kPeakForceTol = 1e-4;
constexpr double kPeakOverlapTol = 1e-4;
constexpr double kReboundTol = 1e-5;
constexpr double kPhases[] = {0.0, 0.25, 0.5, 0.75};

/// Worst relative errors over the entry phases of one impact configuration, with the values.
struct Worst {
  double err[4] = {};
  double got[4] = {}, expected[4] = {};
  void add(int k, double g, double e) {
    if (rel_error(g, e) >= err[k]) {
      err[k] = rel_error(g, e);
      got[k] = g;
      expected[k] = e;
    }
  }
  void check(const char* part, const char* test, double dt, double v) const {
    static const char* names[4] = {"t_c", "F_max", "delta_max", "rebound"};
    static const double tols[4] = {kDurationTol, kPeakForceTol, kPeakOverlapTol, kReboundTol};
    for (int k = 0; k < 4; ++k) {
      report(part, test, names[k], got[k], expected[k], dt);
      EXPECT_LE(err[k], tols[k]) << part << " test " << test << " " << names[k] << " at v = " << v;
    }
  }
};

TEST(ChungOoi, HertzDurationConstant) {
  // The hard-coded mpmath constant against the Beta-function form evaluated here with std::tgamma.
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  EXPECT_NEAR(kHertzDurationConstant, 2.0 * std::pow(15.0 / 16.0, 0.4) * 0.4 * beta, 1e-14);
  EXPECT_NEAR(kHertzDurationConstant, 2.868, 5e-4);  // Chung & Ooi's 2.868
}

// Test 1: identical spheres (r = 10 mm), v0 = 0.1, 1, 10 m/s each, relative approach speed v = 2 v0;
// m* = m / 2, Hertz R* = r / 2, linear R = 2 r r / (r + r) = r.
template <class Model, class Params, class AnalyticOf>
void test1(const char* part, const Params& p, AnalyticOf analytic_of) {
  const double r = 0.01;
  for (double v0 : {0.1, 1.0, 10.0}) {
    const double v = 2 * v0;
    const Analytic a = analytic_of(sphere_mass(r) / 2, r, v);
    const double dt = a.duration / 200;
    Worst w;
    for (double phase : kPhases) {
      const Measured s = pair_impact<Model>(p, r, v0, dt, phase);
      ASSERT_TRUE(s.separated);
      w.add(0, s.duration(), a.duration);
      w.add(1, s.peak_force, a.peak_force);
      w.add(2, s.peak_overlap, a.peak_overlap);
      w.add(3, s.velocity_j.x - s.velocity_i.x, v);  // separation speed after the contact
      // Central, frictionless: the spheres stay on the x axis and do not spin.
      EXPECT_EQ(s.velocity_i.y, 0.0);
      EXPECT_EQ(thmc::norm(s.angular_velocity_i), 0.0);
      EXPECT_NEAR(s.velocity_i.x, -s.velocity_j.x, 1e-14 * v);  // momentum
    }
    w.check(part, "1", dt, v);
  }
}

Analytic hertz_pair(double ms, double r, double v) { return hertz_analytic(ms, r / 2, v); }
Analytic linear_pair(double ms, double r, double v) { return linear_analytic(ms, 2 * r * r / (r + r), v); }
Analytic hertz_wall(double m, double r, double v) { return hertz_analytic(m, r, v); }
Analytic linear_wall(double m, double r, double v) { return linear_analytic(m, 2 * r, v); }

TEST(ChungOoi, Test1SphereSphereHertz) { test1<Hertz>("hertz", hertz_parameters(0.0), hertz_pair); }
TEST(ChungOoi, Test1SphereSphereLinear) { test1<Linear>("linear", linear_parameters(0.0), linear_pair); }

// Test 2: sphere (r = 10 mm) on a wall of the same material at 0.2 .. 20 m/s: m* = m, Hertz
// R* = r with E* = E / (2 (1 - nu^2)), linear R = 2 r.
template <class Model, class Params, class AnalyticOf>
void test2(const char* part, const Params& p, AnalyticOf analytic_of) {
  const double r = 0.01;
  for (double v : {0.2, 2.0, 3.9, 20.0}) {
    const Analytic a = analytic_of(sphere_mass(r), r, v);
    const double dt = a.duration / 200;
    Worst w;
    for (double phase : kPhases) {
      const Measured s = wall_impact<Model>(p, r, 0.0, v, dt, phase);
      ASSERT_TRUE(s.separated);
      w.add(0, s.duration(), a.duration);
      w.add(1, s.peak_force, a.peak_force);
      w.add(2, s.peak_overlap, a.peak_overlap);
      w.add(3, s.velocity_i.z, v);  // rebound speed, away from the wall
      EXPECT_EQ(s.velocity_i.x, 0.0);
      EXPECT_EQ(thmc::norm(s.angular_velocity_i), 0.0);
    }
    w.check(part, "2", dt, v);
  }
}

TEST(ChungOoi, Test2SphereWallHertz) { test2<Hertz>("hertz", hertz_parameters(0.0), hertz_wall); }
TEST(ChungOoi, Test2SphereWallLinear) { test2<Linear>("linear", linear_parameters(0.0), linear_wall); }

TEST(ChungOoi, ConvergesAtSecondOrder) {
  // Halving dt divides the errors of test 1 by ~4 (measured 3.98 .. 4.0 for t_c): the residuals are
  // time-step errors of the integration, not a defect of the force law. At least 3.5 is required.
  const double r = 0.01, v0 = 1.0, m = sphere_mass(r);
  auto errors = [&](auto model_tag, const auto& p, const Analytic& a, int divisions) {
    using Model = typename decltype(model_tag)::type;
    const Measured s = pair_impact<Model>(p, r, v0, a.duration / divisions, 0.3);
    return std::array<double, 2>{rel_error(s.duration(), a.duration), rel_error(s.peak_overlap, a.peak_overlap)};
  };
  struct HertzTag { using type = Hertz; };
  struct LinearTag { using type = Linear; };
  const Analytic ah = hertz_pair(m / 2, r, 2 * v0), al = linear_pair(m / 2, r, 2 * v0);
  for (int divisions : {100, 200}) {
    const auto h1 = errors(HertzTag{}, hertz_parameters(0.0), ah, divisions);
    const auto h2 = errors(HertzTag{}, hertz_parameters(0.0), ah, 2 * divisions);
    const auto l1 = errors(LinearTag{}, linear_parameters(0.0), al, divisions);
    const auto l2 = errors(LinearTag{}, linear_parameters(0.0), al, 2 * divisions);
    std::printf("  t_c / dt = %d -> %d: t_c error hertz %.3e -> %.3e, linear %.3e -> %.3e\n", divisions,
                2 * divisions, h1[0], h2[0], l1[0], l2[0]);
    EXPECT_GE(h1[0] / h2[0], 3.5);
    EXPECT_GE(l1[0] / l2[0], 3.5);
    // The linear oscillator's leapfrog period error, in closed form: w_h = (2/dt) asin(w dt / 2).
    const double wdt = kPi / divisions;
    const double exact_ratio = (wdt / 2) / std::asin(wdt / 2);  // t_c,h / t_c
    EXPECT_NEAR(1.0 - l1[0], exact_ratio, 2e-7);
  }
}

// Oblique impact with gross sliding (Chung & Ooi test 4): r = 2.5 mm, |v| = 3.9 m/s, mu = 0.092, at
// 50 .. 80 deg from the wall normal. Rigid-body impulse theory with sliding throughout: the
// tangential impulse is mu times the normal impulse m (1 + e_n) v_n, so at the contact point
//   e_t = (v_t' - w' r) / v_t = 1 - mu (1 + e_n)(1 + m r^2 / I) v_n / v_t,   w' = 2.5 mu (1 + e_n) v_n / r,
// with e_n = 1 (elastic). Sign convention: the sphere moves +x over the wall below it; w_y > 0 is
// forward rolling (a rolling sphere has v_x = w_y r), so the contact-point velocity is v_x - w_y r
// (the usual v_t' + w' r with w' counted the other way round). Sliding holds throughout when the
// contact point never stops, tan(theta) > 7 mu (theta > 32.8 deg), and when the shear spring
// outruns the growth of the cap, k_t v_slip > mu dF_n/dt; the test checks the result of both: the
// shear force sits on mu F_n at every contact step.
//
// Tolerance. The friction force acts at the law's contact point, the middle of the overlap, so its
// lever is r - delta / 2 and not the rigid r: the spin is lower than the rigid-body value by a
// weighted mean of delta / (2 r), between 0 and delta_max / (2 r) (measured 0.82 delta_max / (2 r)
// for Hertz, pi/4 for the linear spring, the F-weighted mean of a sine; independent of dt). Hertz at
// 50 deg: delta_max / (2 r) = 1.5e-3. So w' must lie in
//   [w_rigid (1 - delta_max / (2 r)) - tol, w_rigid + tol],
// and e_t correspondingly in [e_t,rigid - tol, e_t,rigid + r w_rigid delta_max / (2 r v_t) + tol],
// tol = 5e-5 relative for the time-step error (e_n - 1 measured 1e-6, sampling does not enter:
// the impulses are sums over steps; the sliding impulse is exactly mu times the normal one).
template <class Model, class Params, class AnalyticOf>
void oblique(const char* part, const Params& p, AnalyticOf analytic_of) {
  const double r = 0.0025, speed = 3.9, mu = p.particle.friction, m = sphere_mass(r);
  constexpr double tol = 5e-5;
  for (double deg : {50.0, 60.0, 70.0, 80.0}) {
    const double theta = deg * kPi / 180;  // from the wall normal
    const double vt = speed * std::sin(theta), vn = speed * std::cos(theta);
    const Analytic a = analytic_of(m, r, vn);
    const double dt = a.duration / 200;
    const double en = 1.0, m_r2_over_I = 2.5;
    const double et_rigid = 1.0 - mu * (1 + en) * (1 + m_r2_over_I) * vn / vt;
    const double w_rigid = 2.5 * mu * (1 + en) * vn / r;
    const double lever = a.peak_overlap / (2 * r);
    for (double phase : kPhases) {
      const Measured s = wall_impact<Model>(p, r, vt, vn, dt, phase);
      ASSERT_TRUE(s.separated);
      // The premise: gross sliding at every contact step.
      EXPECT_EQ(s.capped_steps, s.contact_steps) << part << " " << deg << " deg";
      EXPECT_NEAR(s.velocity_i.z / vn, en, 1e-5);  // elastic normal rebound
      const double w = s.angular_velocity_i.y;
      const double et = (s.velocity_i.x - w * r) / vt;
      if (phase == kPhases[0]) {
        char name[32];
        std::snprintf(name, sizeof name, "e_t %2.0f deg", deg);
        report(part, "oblique", name, et, et_rigid, dt);
        std::snprintf(name, sizeof name, "w %2.0f deg", deg);
        report(part, "oblique", name, w, w_rigid, dt);
      }
      EXPECT_GE(w, w_rigid * (1 - lever - tol)) << part << " " << deg << " deg";
      EXPECT_LE(w, w_rigid * (1 + tol)) << part << " " << deg << " deg";
      EXPECT_GE(et, et_rigid - tol * et_rigid) << part << " " << deg << " deg";
      EXPECT_LE(et, et_rigid + r * w_rigid * lever / vt + tol * et_rigid) << part << " " << deg << " deg";
      // The looser 0.5 % form holds as well.
      EXPECT_LE(rel_error(et, et_rigid), 5e-3);
      EXPECT_LE(rel_error(w, w_rigid), 5e-3);
      // The tangential velocity of the centre: v_t' = v_t - mu (1 + e_n) v_n, to the e_n error.
      EXPECT_NEAR(s.velocity_i.x, vt - mu * (1 + en) * vn, 1e-5 * vt);
    }
  }
}

TEST(ChungOoi, ObliqueSlidingImpactHertz) { oblique<Hertz>("hertz", hertz_parameters(0.092), hertz_wall); }
TEST(ChungOoi, ObliqueSlidingImpactLinear) { oblique<Linear>("linear", linear_parameters(0.092), linear_wall); }

}  // namespace
