// A free bonded pair spinning about an axis normal to the bond, integrated the way a host does it:
// the test's own leapfrog (positions x_n with velocities v_(n-1/2)), not prescribed kinematics.
// A rigidly spinning pair must keep its length to the centripetal stretch and keep its bond,
// whatever the angle per step (docs/physics.md section 4.3).
#include <gtest/gtest.h>

#include <thmc/bond.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using V = thmc::Vec3<double>;
using Model = thmc::ContactModel<double, thmc::feature::full>;

constexpr double pi = 3.14159265358979323846;

/// What the host passes as the velocity at the force evaluation of x_n.
enum class Host {
  leapfrog,        ///< v_(n-1/2): leapfrog, and velocity Verlet's half-kicked velocity (LAMMPS)
  on_step_velocity ///< v_n estimated as v_(n-1/2) + a_(n-1) dt / 2 (hosts with velocity-dependent forces)
};

struct SpinResult {
  double centripetal_stretch = 0;  ///< m, (d - d0) of steady rotation
  double min_stretch = 0, max_stretch = 0;  ///< m, extremes of d - d0 over the run
  double max_shear_ratio = 0;      ///< max |F_s,b| / tension of steady rotation
  double spin_mismatch = 0;        ///< max |w_i . z - orbit rate| / Omega at the end
  double angle = 0;                ///< rad turned
  bool intact = false;
};

struct Sphere {
  V x, v, w;  // position (x_n), velocity and angular velocity (at n - 1/2)
  double mass, inertia;
};

SpinResult spin(double omega, double dt, double total_angle, Host host) {
  const double r = 1e-4, density = 2650, gap0 = 2e-6, d0 = 2 * r + gap0;
  const double mass = density * 4.0 / 3.0 * pi * r * r * r, inertia = 0.4 * mass * r * r;
  const double kn = 2e5;
  // Strong, stiff cement (hand-made, independent of the property code): holds the centripetal
  // tension of 1e5 rad/s (about 0.011 N) with a wide margin.
  const thmc::BondProperties<double> bond{kn, 1e-4, 1.0, 10.0, 9e-5};
  thmc::ContactParameters<double> params{};
  validate(params);

  SpinResult out;
  // Steady rotation: K_nb s = m Omega^2 (d0 + s) / 2, the bond in tension T = K_nb s.
  out.centripetal_stretch = mass * omega * omega * d0 / 2 / (kn - mass * omega * omega / 2);
  const double tension = kn * out.centripetal_stretch, d = d0 + out.centripetal_stretch;

  // Start in steady rotation: the bond along x, stretched and in tension, the spin about z through
  // the centre of mass; the leapfrog velocities are those of half a step earlier.
  const V axis{0, 0, 1};
  Sphere a{{-d / 2, 0, 0}, {}, axis * omega, mass, inertia};
  Sphere b{{d / 2, 0, 0}, {}, axis * omega, mass, inertia};
  const double back = -omega * dt / 2;
  a.v = thmc::cross(axis * omega, thmc::rotate_about(a.x, axis, back));
  b.v = thmc::cross(axis * omega, thmc::rotate_about(b.x, axis, back));
  // The bond formed at d0 and is now loaded by the stretch (one step at dt = 0 records the frame).
  Model::State state = Model::create_bond(Model::State{}, bond);
  state = Model::step(params, state, thmc::PairKinematics<double>{a.x, b.x, {}, {}, {}, {}, r, r}, 0.0, 0).state;
  state.bond_normal_force = -tension;  // compression > 0

  out.min_stretch = out.max_stretch = out.centripetal_stretch;
  V accel_a{}, accel_b{}, alpha_a{}, alpha_b{};  // a_(n-1), for the on-step estimate
  const long steps = std::lround(total_angle / (omega * dt));
  for (long n = 0; n < steps; ++n) {
    thmc::PairKinematics<double> k{a.x, b.x, a.v, b.v, a.w, b.w, r, r};
    if (host == Host::on_step_velocity) {
      k.velocity_i = a.v + accel_a * (dt / 2);
      k.velocity_j = b.v + accel_b * (dt / 2);
      k.angular_velocity_i = a.w + alpha_a * (dt / 2);
      k.angular_velocity_j = b.w + alpha_b * (dt / 2);
    }
    const auto res = Model::step(params, state, k, dt, n);
    state = res.state;
    if (!Model::bonded(state)) break;
    accel_a = res.forces.force_i * (1 / a.mass);
    accel_b = res.forces.force_i * (-1 / b.mass);
    alpha_a = res.forces.torque_i * (1 / a.inertia);
    alpha_b = res.forces.torque_j * (1 / b.inertia);
    // Leapfrog: v_(n+1/2) = v_(n-1/2) + a_n dt, x_(n+1) = x_n + v_(n+1/2) dt.
    a.v += accel_a * dt;
    b.v += accel_b * dt;
    a.w += alpha_a * dt;
    b.w += alpha_b * dt;
    a.x += a.v * dt;
    b.x += b.v * dt;
    const double stretch = thmc::norm(b.x - a.x) - d0;
    out.min_stretch = std::min(out.min_stretch, stretch);
    out.max_stretch = std::max(out.max_stretch, stretch);
    out.max_shear_ratio = std::max(out.max_shear_ratio, thmc::norm(state.bond_shear_force) / tension);
    out.angle = omega * dt * double(n + 1);
  }
  out.intact = Model::bonded(state);
  const V rel = b.x - a.x, vrel = b.v - a.v;
  const double orbit_rate = thmc::cross(rel, vrel).z / thmc::dot(rel, rel);
  out.spin_mismatch = std::max(std::fabs(a.w.z - orbit_rate), std::fabs(b.w.z - orbit_rate)) / omega;
  return out;
}

void report(const char* host, double omega, double dt, const SpinResult& s) {
  std::printf("%-16s Omega %.0e rad/s, %.0e rad/step, %6.0f rad: stretch in [%.6f, %.6f] x s_c "
              "(s_c = %.3g m), |F_s,b|/T <= %.2g, spin - orbit %.2g Omega, %s\n",
              host, omega, omega * dt, s.angle, s.min_stretch / s.centripetal_stretch,
              s.max_stretch / s.centripetal_stretch, s.centripetal_stretch, s.max_shear_ratio, s.spin_mismatch,
              s.intact ? "intact" : "BROKEN");
}

struct Case {
  double omega, dt;
};

// 1e-4 to 1e-2 rad per step; dt below a third of the pair's critical step (about 3e-7 s).
constexpr Case cases[] = {{1e3, 1e-7}, {1e4, 1e-7}, {1e5, 1e-7}, {1e5, 2e-8}};

void expect_rigid(const SpinResult& s, const Case& c) {
  EXPECT_TRUE(s.intact) << "Omega " << c.omega;
  EXPECT_GE(s.angle, 999.0) << "Omega " << c.omega;
  // Started in steady rotation, the length stays at d0 + s_c: nothing accumulates on top of it.
  const double sc = s.centripetal_stretch;
  EXPECT_GE(s.min_stretch, (1 - 1e-3) * sc) << "Omega " << c.omega;
  EXPECT_LE(s.max_stretch, (1 + 1e-3) * sc) << "Omega " << c.omega;
  // The shear spring stays a small fraction of the tension: below a tenth of the angle per step.
  EXPECT_LT(s.max_shear_ratio, 0.1 * c.omega * c.dt) << "Omega " << c.omega;
}

TEST(SpinningBondedPair, KeepsItsLengthAndBondUnderLeapfrog) {
  for (const Case& c : cases) {
    const SpinResult s = spin(c.omega, c.dt, 1000, Host::leapfrog);
    report("leapfrog", c.omega, c.dt, s);
    expect_rigid(s, c);
  }
}

TEST(SpinningBondedPair, KeepsItsLengthAndBondWithOnStepVelocities) {
  for (const Case& c : cases) {
    const SpinResult s = spin(c.omega, c.dt, 1000, Host::on_step_velocity);
    report("on-step velocity", c.omega, c.dt, s);
    expect_rigid(s, c);
  }
}

}  // namespace
