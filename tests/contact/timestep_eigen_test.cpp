// The time-step bounds against the exact largest frequency of assembled stiffness matrices
// (Eigen's symmetric eigensolver, in long double so that its own rounding stays far below the
// library's): a bound must never exceed the true critical step. Also measures, for equal, 1:10 and
// 1:100 radii, bonded, overlapping and both, the per-contact estimate against the exact step and
// against the instability threshold of leapfrog integration of the law itself (printed as a table,
// docs/physics.md section 12).
#include <thmc/law.hpp>
#include <thmc/bond/properties.hpp>
#include <thmc/contact/timestep.hpp>
#include <thmc/math/vec3.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using Ld = long double;
using Mat = Eigen::Matrix<Ld, Eigen::Dynamic, Eigen::Dynamic>;
using Vec = Eigen::Matrix<Ld, Eigen::Dynamic, 1>;
using VL = thmc::Vec3<Ld>;

// One spring contact of an assembly, in long double (exact copies of the library's inputs).
struct Contact {
  int i, j;
  VL normal;  // unit, from i to j
  Ld lever_i, lever_j;
  Ld kn, ks, kr, kt;
};

struct Body {
  Ld mass, inertia;
};

void put(Vec& g, int dof, const VL& v) {
  g[dof] = v.x;
  g[dof + 1] = v.y;
  g[dof + 2] = v.z;
}

// Stiffness matrix over the 6N DOFs (u_b, theta_b per body): k g g^T for every spring, g its
// generalised direction (the relative motion of the contact, contact/kinematics.hpp).
Mat assemble(int n_bodies, const std::vector<Contact>& contacts) {
  const int n = 6 * n_bodies;
  Mat K = Mat::Zero(n, n);
  for (const Contact& c : contacts) {
    const VL nn = c.normal;
    const VL helper = std::fabs(nn.x) < 0.9L ? VL{1, 0, 0} : VL{0, 1, 0};
    VL t1 = thmc::cross(nn, helper);
    t1 *= 1 / thmc::norm(t1);
    const VL t2 = thmc::cross(nn, t1);
    const int ui = 6 * c.i, ti = ui + 3, uj = 6 * c.j, tj = uj + 3;
    Vec g = Vec::Zero(n);
    put(g, ui, nn);
    put(g, uj, -nn);
    K += c.kn * g * g.transpose();
    for (const VL& t : {t1, t2}) {
      g.setZero();  // slip at the contact point: (u_i - u_j) + (a_i theta_i + a_j theta_j) x n
      put(g, ui, t);
      put(g, uj, -t);
      put(g, ti, thmc::cross(nn, t) * c.lever_i);
      put(g, tj, thmc::cross(nn, t) * c.lever_j);
      K += c.ks * g * g.transpose();
      g.setZero();  // rolling: theta_i - theta_j about t
      put(g, ti, t);
      put(g, tj, -t);
      K += c.kr * g * g.transpose();
    }
    g.setZero();
    put(g, ti, nn);
    put(g, tj, -nn);
    K += c.kt * g * g.transpose();
  }
  return K;
}

// 2 / sqrt(largest eigenvalue of M^-1/2 K M^-1/2).
Ld exact_critical_step(const Mat& K, const std::vector<Body>& bodies) {
  const int n = static_cast<int>(bodies.size());
  Vec s(6 * n);
  for (int b = 0; b < n; ++b)
    for (int d = 0; d < 3; ++d) {
      s[6 * b + d] = 1 / std::sqrt(bodies[b].mass);
      s[6 * b + 3 + d] = 1 / std::sqrt(bodies[b].inertia);
    }
  const Mat A = s.asDiagonal() * K * s.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Mat> es(A, Eigen::EigenvaluesOnly);
  return 2 / std::sqrt(es.eigenvalues().maxCoeff());
}

template <class Real>
Ld exact_pair_step(const thmc::ContactStiffness<Real>& k, const thmc::BodyInertia<Real>& bi,
                   const thmc::BodyInertia<Real>& bj, VL normal = {1, 0, 0}) {
  const Contact c{0, 1, normal, Ld(bi.lever), Ld(bj.lever), Ld(k.normal), Ld(k.shear), Ld(k.rolling), Ld(k.twisting)};
  return exact_critical_step(assemble(2, {c}), {{Ld(bi.mass), Ld(bi.inertia)}, {Ld(bj.mass), Ld(bj.inertia)}});
}

// The estimate before the exact tangential block: the shear and rolling eigenvalues added.
double additive_critical_step(const thmc::ContactStiffness<double>& k, const thmc::BodyInertia<double>& i,
                              const thmc::BodyInertia<double>& j) {
  const double inv_m = 1 / i.mass + 1 / j.mass, inv_I = 1 / i.inertia + 1 / j.inertia;
  const double tangential =
      k.shear * (inv_m + i.lever * i.lever / i.inertia + j.lever * j.lever / j.inertia) + k.rolling * inv_I;
  return 2 / std::sqrt(std::fmax(k.normal * inv_m, std::fmax(tangential, k.twisting * inv_I)));
}

// A random pair: radii up to 1:100 (a quarter equal), gap or overlap, stiffnesses over six
// decades with shear, rolling and twisting each sometimes absent, densities of sand to steel.
template <class Real>
struct RandomPair {
  thmc::ContactStiffness<Real> k;
  thmc::BodyInertia<Real> i, j;
};

template <class Real>
RandomPair<Real> random_pair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double ri = 1e-4 * std::pow(10.0, u(rng) - 0.5);
  const double rj = u(rng) < 0.25 ? ri : ri * std::pow(10.0, 4 * u(rng) - 2);
  const double rmin = std::fmin(ri, rj), R = ri * rj / (ri + rj);
  const double gap = rmin * (0.2 * u(rng) - 0.05);
  const auto body = [&](double r) {
    const double m = (2000 + 6000 * u(rng)) * 4.18879 * r * r * r;
    return thmc::BodyInertia<Real>{Real(m), Real(0.4 * m * r * r), Real(r + gap / 2)};
  };
  const double kn = std::pow(10.0, 3 + 6 * u(rng));
  const auto maybe = [&](double v) { return u(rng) < 0.1 ? 0.0 : v; };
  RandomPair<Real> p;
  p.k = {Real(kn), Real(maybe(kn * 1.5 * u(rng))), Real(maybe(kn * R * R * u(rng))), Real(maybe(kn * R * R * u(rng)))};
  p.i = body(ri);
  p.j = body(rj);
  if (u(rng) < 0.5) std::swap(p.i, p.j);
  return p;
}

TEST(TimeStepBounds, PairEstimateIsTheExactStepRoundedDownForRandomPairs) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  Ld worst = 2, best = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const RandomPair<double> p = random_pair<double>(rng);
    VL n{Ld(u(rng) - 0.5), Ld(u(rng) - 0.5), Ld(u(rng) - 0.5)};
    n *= 1 / thmc::norm(n);
    const Ld exact = exact_pair_step(p.k, p.i, p.j, trial % 2 ? n : VL{1, 0, 0});
    const Ld estimate = thmc::pair_critical_time_step(p.k, p.i, p.j);
    ASSERT_LE(estimate, exact) << "trial " << trial;      // never above, without tolerance
    ASSERT_GE(estimate, exact * (1 - 1e-13L)) << "trial " << trial;  // and the exact value to 1e-13
    worst = std::fmin(worst, estimate / exact);
    best = std::fmax(best, estimate / exact);
  }
  std::printf("[ measured ] double: pair estimate / exact critical step %.17Lg .. %.17Lg\n", worst, best);
}

TEST(TimeStepBounds, FloatPairEstimateNeverExceedsTheExactStep) {
  std::mt19937_64 rng(7);
  Ld worst = 2;
  for (int trial = 0; trial < 3000; ++trial) {
    const RandomPair<float> p = random_pair<float>(rng);
    const Ld exact = exact_pair_step(p.k, p.i, p.j);
    const Ld estimate = thmc::pair_critical_time_step(p.k, p.i, p.j);
    ASSERT_LE(estimate, exact) << "trial " << trial;
    ASSERT_GE(estimate, exact * (1 - 1e-5L)) << "trial " << trial;
    worst = std::fmin(worst, estimate / exact);
  }
  std::printf("[ measured ] float: pair estimate / exact critical step >= %.9Lg\n", worst);
}

TEST(TimeStepBounds, ShearAndRollingOfEqualSpheresAreIndependentModes) {
  // Equal spheres: the 2 x 2 block is diagonal, the step is set by the larger of the two alone.
  const thmc::BodyInertia<double> b{1.1100294e-8, 4.4401176e-17, 1e-4};
  const thmc::ContactStiffness<double> k{2e4, 2.8e4, 2e-4, 0};
  const double shear = k.shear * 2 * (1 / b.mass + b.lever * b.lever / b.inertia), rolling = k.rolling * 2 / b.inertia;
  EXPECT_NEAR(thmc::pair_critical_time_step(k, b, b), 2 / std::sqrt(std::fmax(shear, rolling)),
              1e-14 * thmc::pair_critical_time_step(k, b, b));
  EXPECT_GT(thmc::pair_critical_time_step(k, b, b), 1.2 * additive_critical_step(k, b, b));
}

TEST(TimeStepBounds, ParticleBoundNeverExceedsTheExactCriticalStepOfRandomClusters) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  Ld worst_ratio = 0, best_ratio = 10;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 6;
    std::vector<thmc::BodyInertia<double>> bodies;
    std::vector<Body> exact_bodies;
    std::vector<double> radius;
    const double spread = trial % 3 == 0 ? 2.0 : 0.3;  // a third with radii over 1:100
    for (int b = 0; b < n; ++b) {
      const double r = 1e-4 * std::pow(10.0, spread * (u(rng) - 0.5)), m = 2650 * 4.18879 * r * r * r;
      radius.push_back(r);
      bodies.push_back({m, 0.4 * m * r * r, r});
      exact_bodies.push_back({Ld(m), Ld(0.4 * m * r * r)});
    }
    std::vector<Contact> contacts;
    std::vector<thmc::ContactStiffness<double>> stiff;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (b != a + 1 && u(rng) < 0.5) continue;  // a chain plus random extra contacts
        VL dir{Ld(u(rng) - 0.5), Ld(u(rng) - 0.5), Ld(u(rng) - 0.5)};
        dir *= 1 / thmc::norm(dir);
        const double kn = 1e5 * std::pow(10.0, 3 * u(rng));
        const double R = radius[a] * radius[b] / (radius[a] + radius[b]);
        const thmc::ContactStiffness<double> k{kn, kn * (0.2 + u(rng)), kn * R * R * u(rng), kn * R * R * u(rng)};
        stiff.push_back(k);
        contacts.push_back({a, b, dir, Ld(radius[a]), Ld(radius[b]), Ld(k.normal), Ld(k.shear), Ld(k.rolling),
                            Ld(k.twisting)});
      }
    const Ld exact = exact_critical_step(assemble(n, contacts), exact_bodies);
    // Per particle (block Gershgorin over all contacts of each sphere).
    std::vector<thmc::ParticleTimeStepBound<double>> per(static_cast<std::size_t>(n));
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const int i = contacts[c].i, j = contacts[c].j;
      per[i].add(stiff[c], bodies[i], bodies[j]);
      per[j].add(stiff[c], bodies[j], bodies[i]);
      // Per contact, each contact alone: never above its own exact step.
      EXPECT_LE(Ld(thmc::pair_critical_time_step(stiff[c], bodies[i], bodies[j])),
                exact_pair_step(stiff[c], bodies[i], bodies[j], contacts[c].normal));
    }
    double bound = HUGE_VAL;
    for (const auto& p : per) bound = std::min(bound, p.critical_time_step());
    EXPECT_LE(Ld(bound), exact) << "trial " << trial;
    worst_ratio = std::max(worst_ratio, bound / exact);
    best_ratio = std::min(best_ratio, bound / exact);
  }
  std::printf("[ measured ] per-particle bound / exact critical step: %.3Lf .. %.3Lf\n", best_ratio, worst_ratio);
  EXPECT_GT(best_ratio, 0.2);  // conservative, but not uselessly so
}

// ---- the table: estimate against the exact step and against the leapfrog instability ----

using Model = thmc::ContactModel<double, thmc::feature::full>;
using V = thmc::Vec3<double>;

// A free pair integrated with the law (kick-drift-kick), i at the origin, j along x. An external
// force pair along the line of centres (a follower load, so it exerts no couple when the pair
// turns) holds an overlapping contact at its initial overlap: the pair starts in equilibrium.
struct Pair {
  Model::Parameters params{};
  Model::State state{};
  thmc::PairKinematics<double> k{};
  double mass_i = 0, mass_j = 0, inertia_i = 0, inertia_j = 0, gap = 0;
  thmc::ContactForces<double> forces{};
  double hold = 0;  // external force on i along +n, on j along -n (N)
  std::int64_t step = 0;

  Pair(double ri, double rj, double gap_, bool bond) : gap(gap_) {
    k.radius_i = ri;
    k.radius_j = rj;
    k.position_j = {ri + rj + gap, 0, 0};
    const auto mass = [](double r) { return 2650 * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r; };
    mass_i = mass(ri);
    mass_j = mass(rj);
    inertia_i = 0.4 * mass_i * ri * ri;
    inertia_j = 0.4 * mass_j * rj * rj;
    if (bond) {
      thmc::HydrateProperties<double> hydrate{};
      hydrate.youngs_modulus = 356.9e6;
      hydrate.compressive_strength = hydrate.tensile_strength = 1e30;  // never breaks here
      state = Model::create_bond(state, thmc::unchecked::bond_properties(ri, rj, gap, thmc::BondParameters<double>{},
                                                                         hydrate),
                                 hydrate.youngs_modulus);
    }
    evaluate(0);
    hold = -forces.force_i.x;
    forces.force_i = V{};
  }
  void evaluate(double dt) {
    forces = Model::update(params, state, k, dt, step++);
    const V d = k.position_j - k.position_i;
    forces.force_i += d * (hold / thmc::norm(d));
  }
  void kick(double h) {
    k.velocity_i += forces.force_i * (h / mass_i);
    k.velocity_j -= forces.force_i * (h / mass_j);
    k.angular_velocity_i += forces.torque_i * (h / inertia_i);
    k.angular_velocity_j += forces.torque_j * (h / inertia_j);
  }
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
  thmc::ContactStiffness<double> stiffness() const {
    return Model::stiffness(params, state, k.radius_i, k.radius_j, gap);
  }
  thmc::BodyInertia<double> body_i() const { return {mass_i, inertia_i, k.radius_i + gap / 2}; }
  thmc::BodyInertia<double> body_j() const { return {mass_j, inertia_j, k.radius_j + gap / 2}; }
};

// Initial velocities that excite every vibration mode of the pair (none of its rigid motions) with
// a displacement amplitude of about `amplitude` (m): the eigenvectors of the assembled matrix.
thmc::PairKinematics<double> excite(const Pair& pair, double amplitude) {
  const auto k = pair.stiffness();
  const thmc::BodyInertia<double> bi = pair.body_i(), bj = pair.body_j();
  const Contact c{0, 1, {1, 0, 0}, Ld(bi.lever), Ld(bj.lever), Ld(k.normal), Ld(k.shear), Ld(k.rolling), Ld(k.twisting)};
  Vec s(12);
  for (int d = 0; d < 3; ++d) {
    s[d] = 1 / std::sqrt(Ld(bi.mass));
    s[3 + d] = 1 / std::sqrt(Ld(bi.inertia));
    s[6 + d] = 1 / std::sqrt(Ld(bj.mass));
    s[9 + d] = 1 / std::sqrt(Ld(bj.inertia));
  }
  const Mat A = s.asDiagonal() * assemble(2, {c}) * s.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Mat> es(A);
  const Ld top = es.eigenvalues().maxCoeff(), scale = Ld(amplitude) * std::sqrt(Ld(std::fmin(bi.mass, bj.mass)));
  Vec y = Vec::Zero(12);
  for (int m = 0; m < 12; ++m)
    if (es.eigenvalues()[m] > 1e-12L * top)  // a vibration mode: velocity amplitude w x displacement
      y += es.eigenvectors().col(m) * (scale * std::sqrt(es.eigenvalues()[m]) * (m % 2 ? 1 : -1) * (1 + Ld(m) / 12));
  const Vec v = s.asDiagonal() * y;
  thmc::PairKinematics<double> kin = pair.k;
  kin.velocity_i = {double(v[0]), double(v[1]), double(v[2])};
  kin.angular_velocity_i = {double(v[3]), double(v[4]), double(v[5])};
  kin.velocity_j = {double(v[6]), double(v[7]), double(v[8])};
  kin.angular_velocity_j = {double(v[9]), double(v[10]), double(v[11])};
  return kin;
}

// True when leapfrog at step dt lets the kinetic energy grow 100-fold within `steps` steps. Started
// in equilibrium, a stable linear mode never exceeds its initial kinetic energy (the scheme
// conserves v^2 + w^2 (1 - w^2 dt^2 / 4) x^2), so growth means instability.
bool unstable(const Pair& start, const thmc::PairKinematics<double>& excited, double dt, int steps) {
  Pair p = start;
  p.k = excited;
  const double e0 = p.kinetic_energy();
  for (int s = 0; s < steps; ++s) {
    p.advance(dt);
    if (!(p.kinetic_energy() < 100 * e0)) return true;
  }
  return false;
}

TEST(TimeStepBounds, EstimateAgainstExactStepAndLeapfrogInstability) {
  // additive: shear and rolling eigenvalues added (the estimate before the exact 2 x 2 block);
  // estimate: pair_critical_time_step; measured: leapfrog instability threshold; ex: exact step.
  std::printf("[ measured ] %-6s %-12s %12s %12s %15s %15s %15s\n", "radii", "contact", "additive/ex", "additive/meas",
              "1-estimate/ex", "measured/ex", "estimate/meas");
  for (const double ratio : {1.0, 10.0, 100.0}) {
    const double ri = 1e-4, rj = ri / ratio;
    for (int kind = 0; kind < 3; ++kind) {  // bonded across a gap, overlapping, bonded and overlapping
      const char* name = kind == 0 ? "bonded" : kind == 1 ? "overlapping" : "both";
      const double gap = kind == 0 ? 0.01 * 2 * rj : -1e-6 * rj;
      const Pair pair(ri, rj, gap, kind != 1);
      const auto k = pair.stiffness();
      const Ld exact = exact_pair_step(k, pair.body_i(), pair.body_j());
      const double estimate = thmc::pair_critical_time_step(k, pair.body_i(), pair.body_j());
      const double additive = additive_critical_step(k, pair.body_i(), pair.body_j());
      // Bisection of the instability threshold in units of the exact step.
      const thmc::PairKinematics<double> excited = excite(pair, 1e-6 * std::fabs(gap));
      double lo = 0.5, hi = 1.5;
      ASSERT_FALSE(unstable(pair, excited, lo * double(exact), 20000)) << name;
      ASSERT_TRUE(unstable(pair, excited, hi * double(exact), 20000)) << name;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (unstable(pair, excited, mid * double(exact), 20000) ? hi : lo) = mid;
      }
      const double measured = 0.5 * (lo + hi);
      std::printf("[ measured ] 1:%-4g %-12s %12.4Lf %12.4Lf %15.2Le %15.10f %15.10Lf\n", ratio, name, additive / exact,
                  additive / exact / measured, 1 - estimate / exact, measured, estimate / exact / measured);
      EXPECT_LE(Ld(estimate), exact) << name;
      EXPECT_GE(Ld(estimate), exact * (1 - 1e-13L)) << name;
      EXPECT_NEAR(measured, 1.0, 1e-6) << name;  // the law's linearisation is the assembled matrix
      if (kind != 1) {
        EXPECT_LT(additive, 0.99 * double(exact)) << name;  // shear and rolling set the step
      }
    }
  }
}

// The estimate is the stability limit of the pair linearised about rest. A bonded pair that also
// spins rigidly about its line of centres (spin rate a fraction of w_max) is printed for
// docs/physics.md section 12: leapfrog integration of the law keeps the bound there too.
TEST(TimeStepBounds, SpinningBondedPairAgainstTheEstimate) {
  for (const double ratio : {1.0, 10.0}) {
    const double ri = 1e-4, rj = ri / ratio, gap = 0.02 * rj;
    const Pair pair(ri, rj, gap, true);
    const double estimate = thmc::pair_critical_time_step(pair.stiffness(), pair.body_i(), pair.body_j());
    for (const double spin : {0.0, 1e-5, 1e-4, 1e-3}) {
      thmc::PairKinematics<double> excited = excite(pair, 1e-6 * gap);
      const V rigid{spin * 2 / estimate, 0, 0};  // about the line of centres: no relative motion
      excited.angular_velocity_i += rigid;
      excited.angular_velocity_j += rigid;
      double lo = 0.01, hi = 1.5;
      ASSERT_TRUE(unstable(pair, excited, hi * estimate, 20000));
      if (unstable(pair, excited, lo * estimate, 20000)) hi = lo;
      for (int it = 0; it < 30 && hi > lo; ++it) {
        const double mid = 0.5 * (lo + hi);
        (unstable(pair, excited, mid * estimate, 20000) ? hi : lo) = mid;
      }
      std::printf("[ measured ] bonded 1:%g spinning at %g w_max about the normal: unstable at %.4f x estimate\n", ratio,
                  spin, hi);
      if (spin == 0) {
        EXPECT_NEAR(hi, 1.0, 1e-6);
      } else {
        // The law centred in time (docs/physics.md section 11) keeps the estimate's bound for a
        // spinning pair (the law before it: 0.62 of it at 1e-3 w_max, equal spheres).
        EXPECT_GT(hi, 0.999);
      }
    }
  }
}

}  // namespace
