// A bonded pair turning about its own axis, about an axis normal to the bond and about an oblique
// axis, perturbed in each mode (relative rolling, lateral velocity, twist, stretch), integrated by
// the test's own leapfrog (positions x_n with velocities v_(n-1/2)): its energy stays bounded with
// no growth per radian turned, at 0.1 to 0.9 of the critical step and 1e2 to 1e5 rad/s
// (docs/physics.md section 11, "Centred in time"). Growth is measured per radian: the largest
// energy error over the second half of the run against the first half. An on-step host (v_n
// estimated as v_(n-1/2) + a_(n-1) dt / 2) with the on-step law is checked at its own bound.
// THMC_SPIN_SWEEP=1 runs every case (all 144), for 1e4 rad at 1e4-1e5 rad/s.
#include <thmc/bond.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using V = thmc::Vec3<double>;
using HalfStep = thmc::ContactModel<double, thmc::feature::full>;
using OnStep = thmc::ContactModel<double, thmc::feature::full | thmc::feature::on_step_velocities>;
constexpr double pi = 3.14159265358979323846;

enum class Axis { own, normal, oblique };
enum class Perturbation { rolling, lateral, twist, stretch, none };
const char* name(Axis a) { return a == Axis::own ? "own axis" : a == Axis::normal ? "normal" : "oblique"; }
const char* name(Perturbation p) {
  return p == Perturbation::rolling ? "rolling" : p == Perturbation::lateral ? "lateral"
                                                : p == Perturbation::twist   ? "twist"
                                                : p == Perturbation::stretch ? "stretch"
                                                                             : "none";
}

struct SpinRun {
  double early = 0, late = 0;  // largest |E - E_0| / E_perturbation over the first and second half
  double angle = 0;            // rad turned
  double shear_early = 0, shear_late = 0;  // largest |bond shear force| (N) over each half
  bool intact = true;
  double growth_per_radian() const { return early > 0 ? std::log(std::max(late, 1e-300) / early) / (angle / 2) : 0; }
};

// 0.1 mm spheres, 2650 kg/m^3, gap 2 um, the bond of the defaults at 278 K, 10 MPa, 3 wt%.
template <class Model>
SpinRun spin(double omega, double step_fraction, double total_angle, Axis axis_kind, Perturbation pert, bool on_step) {
  const double r = 1e-4, gap0 = 2e-6, d0 = 2 * r + gap0;
  const double mass = 2650 * 4.0 / 3.0 * pi * r * r * r, inertia = 0.4 * mass * r * r;
  const typename Model::Parameters params = thmc::ContactParameters<double>{};
  const thmc::BondProperties<double> bond = thmc::bond_properties(
      r, r, gap0, thmc::BondParameters<double>{}, thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 3.0}));
  const double kn = bond.normal_stiffness, nu = thmc::BondParameters<double>{}.poisson_ratio;
  const double ks = kn / (2 * (1 + nu)), kr = bond.rolling_stiffness, kt = kr / (1 + nu);
  typename Model::State s = Model::create_bond(typename Model::State{}, bond);
  const thmc::PairKinematics<double> at_rest{{-d0 / 2, 0, 0}, {d0 / 2, 0, 0}, {}, {}, {}, {}, r, r};
  s = Model::step(params, s, at_rest, 0.0, 0).state;
  const thmc::BodyInertia<double> body{mass, inertia, r};
  const double dt = step_fraction * thmc::pair_critical_time_step(Model::stiffness(params, s, r, r, gap0), body, body);

  const V axis = axis_kind == Axis::own ? V{1, 0, 0} : axis_kind == Axis::normal ? V{0, 0, 1} : V{1, 0, 1} * (1 / std::sqrt(2.0));
  V xa{-d0 / 2, 0, 0}, xb{d0 / 2, 0, 0}, wa = axis * omega, wb = axis * omega;
  // Rigid rotation about the centre, the leapfrog velocities of half a step earlier.
  V va = thmc::cross(axis * omega, thmc::rotate_about(xa, axis, -omega * dt / 2));
  V vb = thmc::cross(axis * omega, thmc::rotate_about(xb, axis, -omega * dt / 2));
  double perturbation_energy = 0;
  switch (pert) {
    case Perturbation::rolling: wa += V{0, 100, 0}, wb -= V{0, 100, 0}, perturbation_energy = inertia * 1e4; break;
    case Perturbation::twist: wa += V{100, 0, 0}, wb -= V{100, 0, 0}, perturbation_energy = inertia * 1e4; break;
    case Perturbation::lateral: va -= V{0, 0.01, 0}, vb += V{0, 0.01, 0}, perturbation_energy = mass * 1e-4; break;
    case Perturbation::stretch: va -= V{0.01, 0, 0}, vb += V{0.01, 0, 0}, perturbation_energy = mass * 1e-4; break;
    case Perturbation::none: perturbation_energy = mass * 1e-4; break;  // errors on the lateral scale
  }
  auto energy = [&](const V& a, const V& b, const V& p, const V& q) {
    return 0.5 * mass * (dot(a, a) + dot(b, b)) + 0.5 * inertia * (dot(p, p) + dot(q, q)) +
           s.bond_normal_force * s.bond_normal_force / (2 * kn) + dot(s.bond_shear_force, s.bond_shear_force) / (2 * ks) +
           dot(s.bond_rolling_moment, s.bond_rolling_moment) / (2 * kr) +
           s.bond_twisting_moment * s.bond_twisting_moment / (2 * kt);
  };
  SpinRun out;
  const long steps = std::lround(total_angle / (omega * dt));
  double e0 = 0;
  thmc::ContactForces<double> last{};
  for (long n = 0; n < steps; ++n) {
    thmc::PairKinematics<double> k{xa, xb, va, vb, wa, wb, r, r};
    if (on_step) {
      k.velocity_i = va + last.force_i * (dt / 2 / mass);
      k.velocity_j = vb - last.force_i * (dt / 2 / mass);
      k.angular_velocity_i = wa + last.torque_i * (dt / 2 / inertia);
      k.angular_velocity_j = wb + last.torque_j * (dt / 2 / inertia);
    }
    const auto res = Model::step(params, s, k, dt, n + 1);
    s = res.state;
    last = res.forces;
    if (!Model::bonded(s)) {
      out.intact = false;
      break;
    }
    const V va0 = va, vb0 = vb, wa0 = wa, wb0 = wb;
    va += res.forces.force_i * (dt / mass);
    vb -= res.forces.force_i * (dt / mass);
    wa += res.forces.torque_i * (dt / inertia);
    wb += res.forces.torque_j * (dt / inertia);
    const double e = energy((va0 + va) * 0.5, (vb0 + vb) * 0.5, (wa0 + wa) * 0.5, (wb0 + wb) * 0.5);
    if (n == 0) e0 = e;
    const double error = std::fabs(e - e0) / perturbation_energy;
    (2 * n < steps ? out.early : out.late) = std::max(2 * n < steps ? out.early : out.late, error);
    double& shear = 2 * n < steps ? out.shear_early : out.shear_late;
    shear = std::max(shear, std::sqrt(dot(s.bond_shear_force, s.bond_shear_force)));
    xa += va * dt;
    xb += vb * dt;
    out.angle = omega * dt * double(n + 1);
  }
  return out;
}

bool sweep() { return std::getenv("THMC_SPIN_SWEEP") != nullptr; }
#if defined(__SANITIZE_ADDRESS__)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif

TEST(SpinAxes, NoGrowthPerRadianUnderLeapfrog) {
  struct Rate {
    double omega, angle;
  };
  const Rate rates[] = {{1e2, 100}, {1e3, 100}, {1e4, 1000}, {1e5, 1000}};
  double worst = 0;
  for (const Rate& rate : rates)
    for (double fraction : {0.1, 0.5, 0.9}) {
      // Sized for the CI budget (the steps grow as 1 / (omega fraction)); THMC_SPIN_SWEEP=1: every
      // case, and 1e4 rad at 1e4-1e5 rad/s.
      const bool run = sweep() || (fraction >= 0.5 && rate.omega >= 1e3) || (fraction == 0.9) ||
                       (fraction == 0.1 && rate.omega == 1e5);
      // Under the sanitizers (memory, not physics): 1e5 rad/s at 0.9 only.
      if (!run || (sanitized && (fraction < 0.9 || rate.omega < 1e5))) continue;
      for (Axis a : {Axis::own, Axis::normal, Axis::oblique})
        for (Perturbation p : {Perturbation::rolling, Perturbation::lateral, Perturbation::twist, Perturbation::stretch}) {
          const double angle = sweep() && rate.omega >= 1e4 ? 10 * rate.angle : rate.angle;
          const SpinRun s = spin<HalfStep>(rate.omega, fraction, angle, a, p, false);
          std::printf("leapfrog %-8s %-7s %.0e rad/s %.1f dt_c %6.0f rad: |dE|/E_p early %.3g late %.3g, growth %.2g /rad%s\n",
                      name(a), name(p), rate.omega, fraction, s.angle, s.early, s.late, s.growth_per_radian(),
                      s.intact ? "" : ", BROKEN");
          EXPECT_TRUE(s.intact) << name(a) << " " << name(p) << " " << rate.omega << " " << fraction;
          // No secular growth: the second half's largest error within 1 % of the first half's.
          EXPECT_LE(s.late, 1.01 * s.early + 1e-9) << name(a) << " " << name(p) << " " << rate.omega << " " << fraction;
          worst = std::max(worst, s.growth_per_radian());
        }
    }
  std::printf("largest growth: %.2g per radian\n", worst);
}

// The spinning pair by itself, unperturbed (on demand, THMC_SPIN_SWEEP=1): started as a rigid
// rotation about an axis with a component normal to the bond, it swings in the bond's stiffest mode
// (its shear spring must give the centripetal force), with an energy error some 100 times that of
// the perturbations above. Over 3e4 rad that swing is steady at 3e4 and 1e5 rad/s up to 0.9 of the
// critical step (docs/physics.md section 11, "The spin's own margin"; the law before the spins'
// mean lever grew from 0.8 at 1e5 rad/s, 1.2-3.9x from the first half to the second at 0.9).
TEST(SpinAxes, UnperturbedFastSpinIsSteadyUpToTheCriticalStep) {
  if (!sweep()) GTEST_SKIP() << "on demand: THMC_SPIN_SWEEP=1 (some 2e7 steps)";
  for (double omega : {3e4, 1e5})
    for (Axis a : {Axis::normal, Axis::oblique})
      for (double fraction : {0.5, 0.7, 0.8, 0.9}) {
        const SpinRun s = spin<HalfStep>(omega, fraction, 3e4, a, Perturbation::none, false);
        std::printf("unperturbed %-7s %.0e rad/s %.1f dt_c %6.0f rad: |dE| / (m 1e-4 m^2/s^2) early %.3g late %.3g; "
                    "largest |F_s| early %.3g N late %.3g N%s\n",
                    name(a), omega, fraction, s.angle, s.early, s.late, s.shear_early, s.shear_late,
                    s.intact ? "" : ", BROKEN");
        EXPECT_TRUE(s.intact) << name(a) << " " << omega << " " << fraction;
        EXPECT_LE(s.late, 1.01 * s.early) << name(a) << " " << omega << " " << fraction;
        EXPECT_LE(s.shear_late, 1.01 * s.shear_early) << name(a) << " " << omega << " " << fraction;
      }
}

// The two host conventions at their bounds: a half-step host at 0.99 of pair_critical_time_step
// stays bounded and one at 1.01 blows up; an on-step host with the on-step law the same at 0.99
// and 1.01 of velocity_timing_step_factor<OnStepVelocities>() (1/sqrt(2)) times it.
TEST(SpinAxes, EachHostConventionIsStableBelowItsBoundAndNotAbove) {
  const double on_step = thmc::velocity_timing_step_factor<thmc::OnStepVelocities>();
  EXPECT_EQ(thmc::velocity_timing_step_factor<thmc::HalfStepVelocities>(), 1.0);
  for (Perturbation p : {Perturbation::stretch, Perturbation::lateral, Perturbation::rolling}) {
    const SpinRun below = spin<HalfStep>(1e4, 0.99, 50, Axis::own, p, false);
    const SpinRun above = spin<HalfStep>(1e4, 1.01, 50, Axis::own, p, false);
    const SpinRun on_below = spin<OnStep>(1e4, 0.99 * on_step, 50, Axis::own, p, true);
    const SpinRun on_above = spin<OnStep>(1e4, 1.01 * on_step, 50, Axis::own, p, true);
    std::printf("%-7s half-step host 0.99 / 1.01: late %.3g / %.3g%s; on-step host 0.99 / 1.01 x 0.707: late %.3g / %.3g%s\n",
                name(p), below.late, above.late, above.intact ? "" : " (broke)", on_below.late, on_above.late,
                on_above.intact ? "" : " (broke)");
    EXPECT_TRUE(below.intact && on_below.intact) << name(p);
    EXPECT_LE(below.late, 1.05 * below.early + 1e-9) << name(p);
    EXPECT_LE(on_below.late, 1.05 * on_below.early + 1e-9) << name(p);
    // The lateral perturbation excites the pair's stiffest mode (shear with rolling), the one that
    // sets pair_critical_time_step: above the bound it blows up within the run.
    if (p == Perturbation::lateral) {
      EXPECT_TRUE(!above.intact || above.late > 1e3) << name(p);
      EXPECT_TRUE(!on_above.intact || on_above.late > 1e3) << name(p);
    }
  }
}

}  // namespace
