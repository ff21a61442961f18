// The stability of a spinning bonded pair, by a method independent of long runs: the pair's steady
// rotation under the test's own leapfrog (positions x_n, velocities v_(n-1/2)) is a fixed point of
// one step seen in the frame turning with it; the step linearised there (central differences in
// long double) has eigenvalues (Floquet multipliers) on the unit circle when no mode grows. A law
// whose increments are not the torques' work at second order in the turn per step puts a pair of
// them off it, one mode growing as another decays (docs/physics.md section 11, "The spin's own
// margin"). Spins about the line of centres, about an axis normal to it and about an oblique axis;
// equal and unequal spheres; 1e4 and 1e5 rad/s; 0.5 and 0.9 of the critical step. And each host
// convention at its own bound (section 12): stable at 0.99 of it, unstable at 1.01.
#include <thmc/bond.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using Real = long double;
using V = thmc::Vec3<Real>;
using Model = thmc::ContactModel<Real, thmc::feature::full>;
using OnStepModel = thmc::ContactModel<Real, thmc::feature::full | thmc::feature::on_step_velocities>;
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using Matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
constexpr Real pi = 3.14159265358979323846264338327950288L;

struct Pair {
  V xa, xb, va, vb, wa, wb;
  V fa, ta, tb;  // the last step's force on a and torques: an on-step host's velocity estimate takes them
  Model::State s;  // (the same State type for both conventions)
};

// Law: the half-step law, or the on-step law with a host that passes v_(n-1/2) + a_(n-1) dt / 2.
template <class Law>
struct Spin {
  static constexpr bool on_step = !Law::half_step_velocities;
  Real ra, rb, ma, mb, ia, ib, dt, omega;
  V axis;
  Model::Parameters params = thmc::ContactParameters<Real>{};

  // Every changing real of the pair (the bond's constants and the codes aside), scaled to order 1.
  template <class F>
  static void walk(Pair& p, Real omega, F&& f) {
    f(p.xa, 1e-4L), f(p.xb, 1e-4L), f(p.va, 10.0L), f(p.vb, 10.0L), f(p.wa, omega), f(p.wb, omega);
    if constexpr (on_step) f(p.fa, 1e-2L), f(p.ta, 1e-7L), f(p.tb, 1e-7L);
    thmc::for_each_field(p.s, [&](const thmc::FieldInfo& info, auto& m) {
      using M = std::decay_t<decltype(m)>;
      if constexpr (std::is_same_v<M, Real> || std::is_same_v<M, V>) {
        const std::string unit = info.unit;
        if (!info.per_bond) f(m, unit == "" ? 1.0L : unit == "m" ? 1e-6L : unit == "N" ? 1e-2L : 1e-7L);
      }
    });
  }
  Vector pack(Pair p) const {
    std::vector<Real> z;
    walk(p, omega, [&](auto& m, Real scale) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, V>) {
        z.push_back(m.x / scale);
        z.push_back(m.y / scale);
        z.push_back(m.z / scale);
      } else {
        z.push_back(m / scale);
      }
    });
    return Eigen::Map<Vector>(z.data(), Eigen::Index(z.size()));
  }
  Pair unpack(Pair p, const Vector& z) const {
    Eigen::Index i = 0;
    walk(p, omega, [&](auto& m, Real scale) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, V>) {
        m = V{z[i], z[i + 1], z[i + 2]} * scale;
        i += 3;
      } else {
        m = z[i++] * scale;
      }
    });
    return p;
  }
  // One leapfrog step; turned back by the spin's angle when seen from the turning frame.
  Pair step(Pair p, bool turning) const {
    thmc::PairKinematics<Real> k{p.xa, p.xb, p.va, p.vb, p.wa, p.wb, ra, rb};
    if constexpr (on_step) {
      k.velocity_i += p.fa * (dt / 2 / ma), k.velocity_j -= p.fa * (dt / 2 / mb);
      k.angular_velocity_i += p.ta * (dt / 2 / ia), k.angular_velocity_j += p.tb * (dt / 2 / ib);
    }
    const typename Law::StepResult r = Law::step(params, p.s, k, dt, 1);
    p.s = r.state;
    p.fa = r.forces.force_i, p.ta = r.forces.torque_i, p.tb = r.forces.torque_j;
    p.va += r.forces.force_i * (dt / ma), p.vb -= r.forces.force_i * (dt / mb);
    p.wa += r.forces.torque_i * (dt / ia), p.wb += r.forces.torque_j * (dt / ib);
    p.xa += p.va * dt, p.xb += p.vb * dt;
    if (turning)
      walk(p, omega, [&](auto& m, Real) {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, V>) m = thmc::rotate_about(m, axis, -omega * dt);
      });
    return p;
  }
  Matrix jacobian(const Pair& p) const {
    const Vector z = pack(p);
    Matrix j(z.size(), z.size());
    for (Eigen::Index c = 0; c < z.size(); ++c) {
      const Real h = 1e-6L;
      Vector up = z, down = z;
      up[c] += h, down[c] -= h;
      j.col(c) = (pack(step(unpack(p, up), true)) - pack(step(unpack(p, down), true))) / (2 * h);
    }
    return j;
  }
};

struct Multipliers {
  Real largest = 0;  // largest |lambda| - 1 over the vibration modes
  Real residual = 0;  // of the steady rotation, |step(z) - z|
};

// r_b: the second sphere's radius; fraction: of pair_critical_time_step.
template <class Law = Model>
Multipliers floquet(V axis, Real omega, Real fraction, Real rb) {
  const Real ra = 1e-4L, gap = 2e-6L, d = ra + rb + gap, rho = 2650;
  Spin<Law> sp{ra, rb, rho * 4 / 3 * pi * ra * ra * ra, rho * 4 / 3 * pi * rb * rb * rb, 0, 0, 0, omega, axis};
  sp.ia = 0.4L * sp.ma * ra * ra, sp.ib = 0.4L * sp.mb * rb * rb;
  const thmc::BondProperties<Real> bond = thmc::bond_properties(
      ra, rb, gap, thmc::BondParameters<Real>{}, thmc::hydrate_properties(thmc::Environment<Real>{278, 10e6, 3}));
  const Real xa = -d * sp.mb / (sp.ma + sp.mb), xb = d * sp.ma / (sp.ma + sp.mb);
  const thmc::PairKinematics<Real> at_rest{{xa, 0, 0}, {xb, 0, 0}, {}, {}, {}, {}, ra, rb};
  const Model::State s = Model::step(sp.params, Model::create_bond(Model::State{}, bond), at_rest, 0, 0).state;
  const thmc::BodyInertia<Real> a{sp.ma, sp.ia, ra}, b{sp.mb, sp.ib, rb};
  sp.dt = fraction * thmc::pair_critical_time_step(Model::stiffness(sp.params, s, ra, rb, gap), a, b);
  // A rigid rotation about the centre of mass (velocities of half a step earlier), run into its swing.
  Pair p{{xa, 0, 0}, {xb, 0, 0}, {}, {}, axis * omega, axis * omega, {}, {}, {}, s};
  p.va = thmc::cross(axis * omega, thmc::rotate_about(p.xa, axis, -omega * sp.dt / 2));
  p.vb = thmc::cross(axis * omega, thmc::rotate_about(p.xb, axis, -omega * sp.dt / 2));
  for (int n = 0; n < 2000; ++n) p = sp.step(p, false);
  // The steady rotation: Newton on step(z) - z = 0 (least squares: the rotation's symmetries
  // leave directions free), then the step linearised about it.
  Multipliers out;
  for (int it = 0; it < 12; ++it) {
    const Vector z = sp.pack(p), g = sp.pack(sp.step(p, true)) - z;
    out.residual = g.norm();
    if (out.residual < 1e-13L) break;
    const Matrix a_minus_1 = sp.jacobian(p) - Matrix::Identity(z.size(), z.size());
    Eigen::JacobiSVD<Matrix> svd(a_minus_1, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(1e-9L);
    p = sp.unpack(p, z - svd.solve(g));
  }
  const Eigen::EigenSolver<Matrix> eigen(sp.jacobian(p));
  for (const std::complex<Real>& l : eigen.eigenvalues())
    if (std::abs(std::arg(l)) > 0.2L) out.largest = std::max(out.largest, std::abs(l) - 1);  // the vibrations
  return out;
}

TEST(SpinFloquet, NoModeOfASpinningBondedPairGrows) {
  const V axes[] = {{1, 0, 0}, {0, 0, 1}, V{1, 0, 1} * (1 / std::sqrt(2.0L))};
  const char* names[] = {"own axis", "normal", "oblique"};
  Real worst = 0;
  for (int a = 0; a < 3; ++a)
    for (Real rb : {1e-4L, 0.5e-4L})
      for (Real omega : {1e4L, 1e5L})
        for (Real fraction : {0.5L, 0.9L}) {
          const Multipliers m = floquet(axes[a], omega, fraction, rb);
          std::printf("%-8s r_j/r_i %.1f %.0e rad/s %.1f dt_c: largest |lambda| - 1 = %.2e (steady rotation to %.1e)\n",
                      names[a], double(rb / 1e-4L), double(omega), double(fraction), double(m.largest),
                      double(m.residual));
          EXPECT_LT(m.residual, 1e-11L) << names[a] << " " << double(omega) << " " << double(fraction);
          // The differences' own noise is below 1e-10; the law before: up to 8e-6 (oblique, 1e5 rad/s, 0.9).
          EXPECT_LT(m.largest, 1e-9L) << names[a] << " " << double(rb) << " " << double(omega) << " " << double(fraction);
          worst = std::max(worst, m.largest);
        }
  std::printf("largest over all cases: %.2e\n", double(worst));
}

// Each convention at its own bound: the half-step law under a half-step host at 0.99 and 1.01
// of pair_critical_time_step, the on-step law under an on-step host at 0.99 and 1.01 of
// velocity_timing_step_factor<OnStepVelocities>() times it. About the line of centres, where the
// rigid start excites no mode: what the multipliers show is the step alone.
TEST(SpinFloquet, EachHostConventionIsStableBelowItsBoundAndNotAbove) {
  const V own{1, 0, 0};
  const Real on_step = thmc::velocity_timing_step_factor<thmc::OnStepVelocities>();
  const Multipliers half_below = floquet<Model>(own, 1e4L, 0.99L, 1e-4L);
  const Multipliers half_above = floquet<Model>(own, 1e4L, 1.01L, 1e-4L);
  const Multipliers on_below = floquet<OnStepModel>(own, 1e4L, 0.99L * on_step, 1e-4L);
  const Multipliers on_above = floquet<OnStepModel>(own, 1e4L, 1.01L * on_step, 1e-4L);
  std::printf("half-step host: |lambda| - 1 = %.2e at 0.99, %.2e at 1.01; on-step host: %.2e at 0.99, %.2e at 1.01\n",
              double(half_below.largest), double(half_above.largest), double(on_below.largest),
              double(on_above.largest));
  EXPECT_LT(half_below.largest, 1e-9L);
  EXPECT_LT(on_below.largest, 1e-9L);
  EXPECT_GT(half_above.largest, 1e-2L);  // a mode grows by more than 1 % per step
  EXPECT_GT(on_above.largest, 1e-2L);
}

}  // namespace
