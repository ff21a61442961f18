// The energy budget (docs/physics.md section 16), checked the way a host sees it: the test's own
// leapfrog (positions x_n with velocities v_(n-1/2)) drives a pair with external forces and
// torques, tallies their work with the centred form of its own step, its kinetic energy at the
// half steps, and the law's increments and stored energy; the balance
//   W_ext = dKE + dU + dissipated - stiffness_change
// must close. Independent checks: Coulomb sliding at its cap dissipates mu F_n v dt per step
// (analytic), the Hertz spring's stored energy is the quadrature of its force, a damped normal
// impact loses 1/2 m* v^2 (1 - e^2) to the dashpots, and switching the budget off changes
// neither the state nor the forces (to the bit).
#include <thmc/bond.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "support/quadrature.hpp"

namespace {

using V = thmc::Vec3<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr unsigned kEnergy = thmc::feature::energy_budget;
using Linear = thmc::ContactModel<double, thmc::feature::full | kEnergy>;
using LinearOff = thmc::ContactModel<double, thmc::feature::full>;
using Hertz = thmc::ContactModel<double, thmc::feature::full | kEnergy | thmc::feature::damping,
                                 thmc::HertzMindlinParticle>;

// External loads on sphere j (index 1); sphere i gets the opposite force and torque, unless the
// host holds it fixed.
struct Load {
  V force, torque;
};

/// Two spheres of radius r, 2650 kg/m^3, integrated by leapfrog under loads(n).
template <class Model>
struct Host {
  typename Model::Parameters params{};
  typename Model::State state{};
  double r = 1e-4, mass = 2650 * 4.0 / 3.0 * kPi * 1e-12, inertia = 0.4 * mass * 1e-8;
  V x[2]{}, v[2]{}, w[2]{};  // v, w: of the half step before x
  bool fixed_i = false;  // sphere i held at rest (its reaction does no work)
  double external_work = 0;
  thmc::EnergyIncrements<double> tally{};
  std::int64_t n = 0;

  thmc::PairKinematics<double> kinematics() const { return {x[0], x[1], v[0], v[1], w[0], w[1], r, r}; }
  double kinetic() const {
    return 0.5 * mass * (dot(v[0], v[0]) + dot(v[1], v[1])) + 0.5 * inertia * (dot(w[0], w[0]) + dot(w[1], w[1]));
  }
  thmc::PairMass<double> masses() const { return {mass, mass}; }
  double stored() const { return Model::stored_energy(params, state, r, r).total(); }

  typename Model::Forces step(double dt, const Load& load) {
    const typename Model::StepResult res = Model::step(params, state, kinematics(), masses(), dt, ++n);
    state = res.state;
    if constexpr (Model::has_energy_budget) tally += res.forces.energy;
    const V f[2] = {res.forces.force_i - load.force, load.force - res.forces.force_i};
    const V t[2] = {res.forces.torque_i - load.torque, res.forces.torque_j + load.torque};
    const V fe[2] = {-load.force, load.force}, te[2] = {-load.torque, load.torque};
    for (int p = fixed_i ? 1 : 0; p < 2; ++p) {
      const V v_new = v[p] + f[p] * (dt / mass), w_new = w[p] + t[p] * (dt / inertia);
      // The centred work of a force at x_n: F . (x_(n+1) - x_(n-1)) / 2.
      external_work += (dot(fe[p], v[p] + v_new) + dot(te[p], w[p] + w_new)) * (dt / 2);
      v[p] = v_new;
      w[p] = w_new;
      x[p] += v[p] * dt;
    }
    return res.forces;
  }
  /// W_ext - dKE - dU - dissipated + stiffness_change since the start (J).
  double residual(double kinetic0, double stored0) const {
    if (std::getenv("THMC_ENERGY_DEBUG"))
      std::printf("W_ext %.6e dKE %.6e dU %.6e dissipated %.6e stiffness_change %.6e\n", external_work,
                  kinetic() - kinetic0, stored() - stored0, tally.dissipated(), tally.stiffness_change);
    return external_work - (kinetic() - kinetic0) - (stored() - stored0) - tally.dissipated() +
           tally.stiffness_change;
  }
};

thmc::BondProperties<double> default_bond(double r, double gap) {
  return thmc::bond_properties(r, r, gap, thmc::BondParameters<double>{},
                               thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 3.0}));
}

template <class Model>
double critical_step(const Host<Model>& h, double gap) {
  const thmc::BodyInertia<double> body{h.mass, h.inertia, h.r};
  thmc::ContactStiffness<double> k = Model::stiffness(h.params, h.state, h.r, h.r, gap);
  if (k.normal == 0) k = Model::stiffness(h.params, h.state, h.r, h.r, -1e-6);
  return thmc::pair_critical_time_step(k, body, body);
}

// A bonded pair pulled, sheared, bent and twisted with growing loads until the bond breaks, then
// left free: the bond's stored energy is released at breakage and the balance closes.
TEST(EnergyBudget, ClosesThroughBreakage) {
  Host<Linear> h;
  const double gap = 2e-6, d = 2 * h.r + gap;
  const thmc::BondProperties<double> bond = default_bond(h.r, gap);
  h.x[0] = {-d / 2, 0, 0};
  h.x[1] = {d / 2, 0, 0};
  h.state = Linear::create_bond(h.state, bond);
  h.state = Linear::step(h.params, h.state, h.kinematics(), 0.0, 0).state;
  const double refine = std::getenv("THMC_ENERGY_DT") ? std::atof(std::getenv("THMC_ENERGY_DT")) : 1.0;
  const double dt = 0.2 * critical_step(h, gap) * refine;
  const double kinetic0 = h.kinetic(), stored0 = h.stored();
  const double R = bond.tensile_resistance, Rb = bond.bond_radius;
  const int steps = int(std::lround(20000 / refine));
  bool broke = false;
  double stored_before_break = 0, released = 0, peak_stored = 0;
  for (int n = 1; n <= steps; ++n) {
    const double s = double(n) / steps;
    const double on = broke ? 0.0 : s;  // the loads stop once the bond has broken
    const Load load{V{1.2 * R, 0.4 * R, 0.2 * R} * on, V{0.1 * R * Rb, 0.1 * R * Rb, 0.2 * R * Rb} * on};
    const double stored_now = h.stored();
    const auto f = h.step(dt, load);
    peak_stored = std::fmax(peak_stored, h.stored());
    if (!broke && !Linear::bonded(h.state)) {
      broke = true;
      stored_before_break = stored_now;
      released = f.energy.breakage;
    }
  }
  ASSERT_TRUE(broke);
  EXPECT_EQ(h.tally.sliding + h.tally.rolling + h.tally.twisting, 0.0);  // no particle contact
  EXPECT_EQ(h.tally.stiffness_change, 0.0);
  // What a breaking bond releases is what it stored, to the last step's change.
  EXPECT_NEAR(released, stored_before_break, 0.05 * stored_before_break);
  EXPECT_GT(released, 0.0);
  const double residual = h.residual(kinetic0, stored0);
  // Second order in dt (measured: 2.8e-11 J at 0.2 of the critical step, 7.1e-12 and 1.8e-12 J at
  // a half and a quarter of it; the pair turns under the loads' couple).
  EXPECT_LT(std::fabs(residual), 1e-3 * released) << "W_ext " << h.external_work << " residual " << residual
                                                          << " peak stored " << peak_stored;
}

// A change of T under load rescales the bond's stiffness at constant force: the stored energy
// changes without work, the host tallies it as its own term (EnergyTally::environment).
TEST(EnergyBudget, EnvironmentUpdateIsItsOwnTerm) {
  using All = thmc::ContactModel<double, thmc::feature::all | kEnergy>;
  Host<All> h;
  const double gap = 2e-6, d = 2 * h.r + gap;
  const thmc::HydrateProperties<double> cold = thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 3.0});
  const thmc::HydrateProperties<double> warm = thmc::hydrate_properties(thmc::Environment<double>{280.0, 10e6, 3.0});
  const thmc::BondProperties<double> bond = default_bond(h.r, gap);
  h.x[0] = {-d / 2, 0, 0};
  h.x[1] = {d / 2, 0, 0};
  h.state = All::create_bond(h.state, bond, cold.youngs_modulus);
  h.state = All::step(h.params, h.state, h.kinematics(), 0.0, 0).state;
  const double dt = 0.2 * critical_step(h, gap);
  const double kinetic0 = h.kinetic(), stored0 = h.stored();
  const double R = 0.1 * bond.tensile_resistance;
  thmc::EnergyTally tally;
  for (int n = 1; n <= 6000; ++n) {
    if (n == 3000) {  // warmer: a softer, weaker bond under the same load
      const double before = h.stored();
      h.state = All::update_environment(h.state, warm);
      tally.environment += h.stored() - before;
    }
    const double s = std::fmin(n / 2000.0, 1.0);
    h.step(dt, Load{V{R, 0.3 * R, 0} * s, V{0, 0, 0.1 * R * bond.bond_radius} * s});
  }
  ASSERT_TRUE(All::bonded(h.state));
  tally.add(h.tally);
  EXPECT_GT(tally.environment, 0.0);  // softer at the same force: more stored
  const double residual = tally.residual(h.external_work, h.kinetic() - kinetic0, h.stored() - stored0);
  // Without the environment term the balance would miss it whole; with it, what is left is the
  // integrator's (measured: 5.6e-14 J, 2.8e-6 of the external work, 0.2 % of the term).
  EXPECT_LT(std::fabs(residual), 1e-2 * tally.environment)
      << "W_ext " << h.external_work << " environment " << tally.environment << " residual " << residual;
}

// Unbonded spheres pressed together, then sheared, bent and twisted past their caps (sliding,
// rolling and twisting slip), then pulled apart (the sliders' energy is lost as they part).
template <class Model>
void slip_and_part(Host<Model>& h, double& kinetic0, double& stored0) {
  const double overlap = 1e-6, d = 2 * h.r - overlap;
  h.params.particle.friction = 0.5;
  h.x[0] = {-d / 2, 0, 0};
  h.x[1] = {d / 2, 0, 0};
  h.state = Model::step(h.params, h.state, h.kinematics(), h.masses(), 0.0, 0).state;
  // THMC_ENERGY_DT=f scales the step by f (the loads keep their times): the residual's order.
  const double refine = std::getenv("THMC_ENERGY_DT") ? std::atof(std::getenv("THMC_ENERGY_DT")) : 1.0;
  const double dt = 0.1 * critical_step(h, -overlap) * refine;
  const double push = Model::step(h.params, h.state, h.kinematics(), h.masses(), 0.0, 0).forces.force_i.x * -1;
  const double mu = h.params.particle.friction, Rc = h.params.particle.rolling_coefficient * h.r;
  const double roll_cap = 0.25 * h.params.particle.crushing_coefficient * push * Rc;
  const double twist_cap = 0.65 * mu * push * Rc;
  kinetic0 = h.kinetic();
  stored0 = h.stored();
  // On a fixed sphere i: loads on j past the caps, alternating so that each slip stays small (a
  // tangential force with the torque that keeps j from rolling under it, a rolling and a twisting
  // torque); then a short pull apart.
  h.fixed_i = true;
  const int steps = int(std::lround(6000 / refine));
  for (int n = 1; n <= steps; ++n) {
    const double s = double(n) / steps;
    const double normal = s < 0.8 ? -push : s < 0.82 ? 2 * push : 0.0;
    const double on = s < 0.8 ? 1.2 : 0.0;
    const auto wave = [&](double period) { return std::sin(2 * kPi * n * refine / period); };
    const double shear = on * mu * push * wave(100);
    const V centres = (h.x[1] - h.x[0]) * (1 / thmc::norm(h.x[1] - h.x[0]));  // the normal load acts along them
    const Load load{centres * normal + V{0, shear, 0},
                    V{on * twist_cap * wave(115), 0, on * roll_cap * wave(85) - h.r * shear}};
    h.step(dt, load);
    if (std::getenv("THMC_ENERGY_TRACE") && n % 300 == 0)
      std::printf("%d gap %.3e y %.3e w %.3e %.3e %.3e res %.3e\n", n, thmc::norm(h.x[1] - h.x[0]) - 2 * h.r,
                  h.x[1].y - h.x[0].y, h.w[1].x, h.w[1].y, h.w[1].z, h.residual(kinetic0, stored0));
  }
}

TEST(EnergyBudget, ClosesThroughSlipAndParting) {
  Host<Linear> h;
  double kinetic0 = 0, stored0 = 0;
  slip_and_part(h, kinetic0, stored0);
  EXPECT_GT(thmc::norm(h.x[1] - h.x[0]), 2 * h.r);  // apart at the end
  EXPECT_GT(h.tally.sliding, 0.0);
  EXPECT_GT(h.tally.rolling, 0.0);
  EXPECT_GT(h.tally.twisting, 0.0);
  EXPECT_EQ(h.tally.stiffness_change, 0.0);
  const double residual = h.residual(kinetic0, stored0);
  // Second order in dt (measured: 9.8e-10 J at 0.1 of the critical step, 2.1e-10 J at half of it).
  EXPECT_LT(std::fabs(residual), 2e-5 * h.tally.dissipated())
      << "W_ext " << h.external_work << " residual " << residual << " sliding " << h.tally.sliding << " rolling "
      << h.tally.rolling << " twisting " << h.tally.twisting;
}

// Hertz-Mindlin grains with dashpots: the tangent stiffnesses follow the overlap
// (stiffness_change) and the dashpots dissipate; the balance still closes.
TEST(EnergyBudget, ClosesForHertzMindlinWithDamping) {
  Host<Hertz> h;
  h.params.particle.youngs_modulus = 7e9;
  h.params.damping.normal_coefficient = Hertz::particle_part::damping_coefficient(0.7);
  h.params.damping.tangential_coefficient = 0.2;
  double kinetic0 = 0, stored0 = 0;
  slip_and_part(h, kinetic0, stored0);
  EXPECT_GT(h.tally.sliding, 0.0);
  EXPECT_GT(h.tally.damping, 0.0);
  EXPECT_NE(h.tally.stiffness_change, 0.0);
  const double residual = h.residual(kinetic0, stored0);
  // The dashpot's work is taken over the step's own rates (first order in dt at the jump where
  // the spheres touch; measured 3.3e-4 of the dissipation at 0.1 of the critical step, 5.7e-5 at
  // half of it).
  EXPECT_LT(std::fabs(residual), 1e-3 * h.tally.dissipated())
      << "W_ext " << h.external_work << " residual " << residual << " dissipated " << h.tally.dissipated() << " damping " << h.tally.damping
      << " stiffness_change " << h.tally.stiffness_change;
}

// At its cap a slider dissipates the cap times the slip: mu F_n |v_t| dt per step (Coulomb).
TEST(EnergyBudget, CoulombSlidingDissipatesCapTimesSlip) {
  const Linear::Parameters params{};
  const double r = 1e-4, overlap = 1e-6, d = 2 * r - overlap, v = 0.1, dt = 1e-8;
  Linear::State s{};
  thmc::PairKinematics<double> k{{0, 0, 0}, {d, 0, 0}, {0, v, 0}, {}, {}, {}, r, r};
  const double fn = 2 * params.particle.youngs_modulus * r * overlap;  // K_np delta, R = r
  double last = 0;
  for (int n = 0; n < 4000; ++n) last = Linear::update(params, s, k, dt, n).energy.sliding;
  const double cap = params.particle.friction * fn;
  ASSERT_NEAR(thmc::norm(s.particle_shear_force), cap, 1e-12 * cap);  // sliding
  EXPECT_NEAR(last, cap * v * dt, 1e-9 * cap * v * dt);
}

// The Hertz spring's stored energy is the work of its force: the quadrature of F_n(delta).
TEST(EnergyBudget, HertzNormalEnergyIsTheIntegralOfItsForce) {
  using H = thmc::ContactModel<double, thmc::feature::particle_only | kEnergy, thmc::HertzMindlinParticle>;
  const H::Parameters params{};
  const double ri = 1e-4, rj = 2e-4;
  for (const double delta : {1e-9, 1e-7, 3e-6}) {
    H::State s{};
    s.gap = -delta;
    const auto quad = thmc_test::tanh_sinh<1>(
        [&](long double x) {
          return std::array<long double, 1>{
              (long double)thmc::hertz_mindlin_contact(params.particle, ri, rj, double(x)).normal_force};
        },
        0.0L, (long double)delta);
    ASSERT_TRUE(quad.converged);
    const double stored = H::stored_energy(params, s, ri, rj).particle_normal;
    EXPECT_NEAR(stored, double(quad.value[0]), 1e-13 * stored) << delta;
  }
}

// A damped normal impact on an equal sphere: the dashpots take 1/2 m* v^2 (1 - e^2).
TEST(EnergyBudget, DampedImpactLosesWhatRestitutionSays) {
  using D = thmc::ContactModel<double, thmc::feature::particle_only | kEnergy | thmc::feature::damping>;
  Host<D> h;
  const double e = 0.6, v0 = 0.05;
  h.params.particle.friction = 0;
  h.params.damping.normal_coefficient = D::particle_part::damping_coefficient(e);
  h.x[0] = {-h.r - 1e-9, 0, 0};
  h.x[1] = {h.r + 1e-9, 0, 0};
  h.v[0] = {v0 / 2, 0, 0};
  h.v[1] = {-v0 / 2, 0, 0};
  const double k = 2 * h.params.particle.youngs_modulus * h.r, m_eff = h.mass / 2;
  const double dt = std::sqrt(m_eff / k) * kPi / 2000;  // 2000 steps per contact
  const double kinetic0 = h.kinetic();
  for (int n = 0; n < 8000; ++n) h.step(dt, Load{});
  const double expected = 0.5 * m_eff * v0 * v0 * (1 - e * e);
  // The linear dashpot switches on with the full impact speed inside a step: e to O(dt / t_c).
  EXPECT_NEAR(h.tally.damping, expected, 2e-3 * expected);
  EXPECT_NEAR(kinetic0 - h.kinetic(), h.tally.damping, 1e-3 * h.tally.damping);  // (the same O(dt) lag)
}

// The budget switched off changes nothing of the step; on, it adds nothing to the state.
TEST(EnergyBudget, OffIsTheSameLawAndStateSize) {
  static_assert(std::is_same_v<LinearOff::Forces, thmc::ContactForces<double>>);
  static_assert(std::is_same_v<Linear::State, LinearOff::State>);  // a host may switch it on for a run
  static_assert(std::is_same_v<thmc::ContactModel<double, thmc::feature::full | thmc::feature::on_step_velocities>::State,
                               LinearOff::State>);
  static_assert(sizeof(LinearOff::Forces) == 4 * sizeof(V));
  Host<Linear> on;
  Host<LinearOff> off;
  double k0 = 0, u0 = 0;
  slip_and_part(on, k0, u0);
  slip_and_part(off, k0, u0);
  EXPECT_EQ(std::memcmp(&off.state, &on.state, sizeof(on.state)), 0);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(std::memcmp(&off.x[p], &on.x[p], sizeof(V)), 0);
    EXPECT_EQ(std::memcmp(&off.w[p], &on.w[p], sizeof(V)), 0);
  }
}

}  // namespace
