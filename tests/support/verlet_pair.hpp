// Test helper: velocity Verlet (kick-drift-kick) integration of two free spheres joined by one contact.
#pragma once

#include <thmc/bond/law.hpp>

#include <cmath>

namespace thmc_test {

template <unsigned Features>
struct VerletPair {
  using Model = thmc::ContactModel<double, Features>;
  using Vec = thmc::Vec3<double>;
  thmc::ContactParameters<double> params{};
  typename Model::State state{};
  thmc::PairKinematics<double> k{};  // positions, velocities, angular velocities, radii
  double mass_i = 0, mass_j = 0, inertia_i = 0, inertia_j = 0;
  thmc::ContactForces<double> forces{};
  std::int64_t step_index = 0;

  static double sphere_mass(double r, double density) { return density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r; }

  void set_spheres(double ri, double rj, double density) {
    k.radius_i = ri;
    k.radius_j = rj;
    mass_i = sphere_mass(ri, density);
    mass_j = sphere_mass(rj, density);
    inertia_i = 0.4 * mass_i * ri * ri;
    inertia_j = 0.4 * mass_j * rj * rj;
  }

  /// Forces at the current positions; the springs advance by the current (half-step) velocities
  /// over dt (dt = 0: initial forces, no increment).
  void evaluate(double dt) {
    const auto r = Model::step(params, state, k, dt, step_index++);
    state = r.state;
    forces = r.forces;
  }

  void kick(double h) {
    k.velocity_i += forces.force_i * (h / mass_i);
    k.velocity_j -= forces.force_i * (h / mass_j);
    k.angular_velocity_i += forces.torque_i * (h / inertia_i);
    k.angular_velocity_j += forces.torque_j * (h / inertia_j);
  }

  /// One step: kick dt/2, drift dt, forces, kick dt/2. Call evaluate(0) once before the first step.
  void advance(double dt) {
    kick(dt / 2);
    k.position_i += k.velocity_i * dt;
    k.position_j += k.velocity_j * dt;
    evaluate(dt);
    kick(dt / 2);
  }

  double kinetic_energy() const {
    return 0.5 * (mass_i * dot(k.velocity_i, k.velocity_i) + mass_j * dot(k.velocity_j, k.velocity_j) +
                  inertia_i * dot(k.angular_velocity_i, k.angular_velocity_i) +
                  inertia_j * dot(k.angular_velocity_j, k.angular_velocity_j));
  }

  double critical_time_step() const {
    const double gap = thmc::norm(k.position_j - k.position_i) - k.radius_i - k.radius_j;
    const auto stiff = Model::stiffness(params, state, k.radius_i, k.radius_j, gap);
    return thmc::pair_critical_time_step(stiff, {mass_i, inertia_i, k.radius_i + gap / 2},
                                         {mass_j, inertia_j, k.radius_j + gap / 2});
  }
};

}  // namespace thmc_test
