// The time-step bounds against the exact largest frequency of assembled stiffness matrices
// (Eigen's symmetric eigensolver): a bound must never exceed the true critical step.
#include <thmc/contact/timestep.hpp>
#include <thmc/math/vec3.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using V = thmc::Vec3<double>;
using Vec6N = Eigen::VectorXd;

struct Contact {
  int i, j;
  V normal;  // unit, from i to j
  double lever_i, lever_j;
  thmc::ContactStiffness<double> k;
};

// Adds k g g^T for one spring with generalised direction g over the 6N DOFs (u_i, theta_i, ...).
void add_spring(Eigen::MatrixXd& K, const Vec6N& g, double k) { K += k * g * g.transpose(); }

void put(Vec6N& g, int dof, const V& v) { g[dof] = v.x; g[dof + 1] = v.y; g[dof + 2] = v.z; }

Eigen::MatrixXd assemble(int n_bodies, const std::vector<Contact>& contacts) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6 * n_bodies, 6 * n_bodies);
  for (const Contact& c : contacts) {
    const V n = c.normal;
    const V helper = std::fabs(n.x) < 0.9 ? V{1, 0, 0} : V{0, 1, 0};
    V t1 = thmc::cross(n, helper);
    t1 *= 1 / thmc::norm(t1);
    const V t2 = thmc::cross(n, t1);
    const int ui = 6 * c.i, ti = ui + 3, uj = 6 * c.j, tj = uj + 3;
    Vec6N g = Vec6N::Zero(6 * n_bodies);
    put(g, ui, n); put(g, uj, -n);
    add_spring(K, g, c.k.normal);
    for (const V& t : {t1, t2}) {
      // relative tangential displacement at the contact point (contact/kinematics.hpp)
      g.setZero(); put(g, ui, t); put(g, uj, -t);
      put(g, ti, thmc::cross(n, t) * c.lever_i); put(g, tj, thmc::cross(n, t) * c.lever_j);
      add_spring(K, g, c.k.shear);
      g.setZero(); put(g, ti, t); put(g, tj, -t);
      add_spring(K, g, c.k.rolling);
    }
    g.setZero(); put(g, ti, n); put(g, tj, -n);
    add_spring(K, g, c.k.twisting);
  }
  return K;
}

double exact_critical_step(const Eigen::MatrixXd& K, const std::vector<thmc::BodyInertia<double>>& bodies) {
  const int n = static_cast<int>(bodies.size());
  Eigen::VectorXd s(6 * n);
  for (int b = 0; b < n; ++b)
    for (int d = 0; d < 3; ++d) {
      s[6 * b + d] = 1 / std::sqrt(bodies[b].mass);
      s[6 * b + 3 + d] = 1 / std::sqrt(bodies[b].inertia);
    }
  const Eigen::MatrixXd A = s.asDiagonal() * K * s.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
  return 2 / std::sqrt(es.eigenvalues().maxCoeff());
}

TEST(TimeStepBounds, NeverExceedTheExactCriticalStepOfRandomClusters) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_ratio = 0, best_ratio = 10;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 6;
    std::vector<thmc::BodyInertia<double>> bodies;
    std::vector<double> radius;
    for (int b = 0; b < n; ++b) {
      const double r = 1e-4 * (0.5 + 2 * u(rng)), m = 2650 * 4.18879 * r * r * r;
      radius.push_back(r);
      bodies.push_back({m, 0.4 * m * r * r, r});
    }
    std::vector<Contact> contacts;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (b != a + 1 && u(rng) < 0.5) continue;  // a chain plus random extra contacts
        V dir{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
        dir *= 1 / thmc::norm(dir);
        const double kn = 1e5 * std::pow(10.0, 3 * u(rng));
        const double R = radius[a] * radius[b] / (radius[a] + radius[b]);
        contacts.push_back({a, b, dir, radius[a], radius[b],
                            {kn, kn * (0.2 + u(rng)), kn * R * R * u(rng), kn * R * R * u(rng)}});
      }
    const double exact = exact_critical_step(assemble(n, contacts), bodies);
    // Per particle (block Gershgorin over all contacts of each sphere).
    std::vector<thmc::ParticleTimeStepBound<double>> per(static_cast<std::size_t>(n));
    for (const Contact& c : contacts) {
      thmc::BodyInertia<double> bi = bodies[c.i], bj = bodies[c.j];
      bi.lever = c.lever_i;
      bj.lever = c.lever_j;
      per[c.i].add(c.k, bi, bj);
      per[c.j].add(c.k, bj, bi);
    }
    double bound = HUGE_VAL;
    for (const auto& p : per) bound = std::min(bound, p.critical_time_step());
    EXPECT_LE(bound, exact * (1 + 1e-12)) << "trial " << trial;
    worst_ratio = std::max(worst_ratio, bound / exact);
    best_ratio = std::min(best_ratio, bound / exact);
    // Per contact, for each contact alone.
    for (const Contact& c : contacts) {
      thmc::BodyInertia<double> bi = bodies[c.i], bj = bodies[c.j];
      bi.lever = c.lever_i;
      bj.lever = c.lever_j;
      std::vector<thmc::BodyInertia<double>> pair{bi, bj};
      Contact local = c;
      local.i = 0;
      local.j = 1;
      EXPECT_LE(thmc::pair_critical_time_step(c.k, bi, bj), exact_critical_step(assemble(2, {local}), pair) * (1 + 1e-12));
    }
  }
  std::printf("[ measured ] per-particle bound / exact critical step: %.3f .. %.3f\n", best_ratio, worst_ratio);
  EXPECT_GT(best_ratio, 0.2);  // conservative, but not uselessly so
}

}  // namespace
