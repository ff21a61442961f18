// thmc::batch::PairBatcher as a neighbour-list host uses it: a small cemented cluster, integrated by
// the test's own leapfrog (x_n with v_(n-1/2)), once with the scalar law in the host's loop and once
// through the batcher, each host with its own arrays. The cluster is a jittered cubic lattice, every
// neighbour pair bonded, pulled apart and spun so that bonds break along the way; each sphere is in up
// to six listed pairs, so one batch holds the same sphere several times. Every step, the forces and
// torques on every sphere, every contact state and the list of broken bonds must be the same in both
// hosts: bit for bit where the build does not contract floating-point expressions (a fused multiply-add
// rounds once where the scalar law rounds twice), otherwise to 1e-12 relative. The same run goes
// through both sphere views (Vec3 arrays, and x, y, z interleaved as LAMMPS stores them) and through
// every width: the native one, 8 lanes, and 1.
#include <thmc/batch.hpp>
#include <thmc/host.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace {

namespace simd = thmc::batch::simd;
using Vec = thmc::Vec3<double>;

#if defined(__FP_FAST_FMA)
constexpr bool kExact = false;  // the compiler may fuse a * b + c
#else
constexpr bool kExact = true;
#endif

struct Listed {
  std::uint32_t i, j;
};

// A host's arrays: spheres, listed pairs and their states.
template <class State>
struct Host {
  std::vector<Vec> x, v, w, f, t;
  std::vector<double> r, m, inertia;
  std::vector<Listed> pairs;
  std::vector<State> states;
  std::vector<std::pair<std::int64_t, std::size_t>> broken;  // (step, pair) of every bond that broke
};

template <class Model>
Host<typename Model::State> make_cluster(std::uint64_t seed) {
  using State = typename Model::State;
  Host<State> h;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 4;  // 4 x 4 x 4 spheres
  const double radius = 1e-4, spacing = 1.999e-4;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const double ri = radius * (1 + 0.005 * u(rng));
        h.x.push_back(Vec{a * spacing, b * spacing, c * spacing} + Vec{u(rng), u(rng), u(rng)} * 2e-6);
        // An expanding, shearing, spinning field: bonds are stretched, sheared, bent and twisted.
        const double s = 2e-3 * (1 + 0.3 * u(rng));
        h.v.push_back(Vec{(a - 1.5) * s, (b - 1.5) * s + 0.02 * (c - 1.5) * s, (c - 1.5) * s});
        h.w.push_back(Vec{u(rng), u(rng), u(rng)} * 10.0);
        h.r.push_back(ri);
        h.m.push_back(2650 * 4.0 / 3.0 * 3.14159265358979 * ri * ri * ri);
        h.inertia.push_back(0.4 * h.m.back() * ri * ri);
      }
  const std::size_t count = h.x.size();
  h.f.assign(count, Vec{});
  h.t.assign(count, Vec{});
  for (std::uint32_t i = 0; i < count; ++i)
    for (std::uint32_t j = i + 1; j < count; ++j) {
      const Vec d = h.x[j] - h.x[i];
      if (thmc::norm(d) > h.r[i] + h.r[j] + 0.3 * radius) continue;
      h.pairs.push_back({i, j});
      State s{};
      if constexpr (Model::has_bond) {
        // Weak bonds of a spread of strengths, so that they break at different steps and in every mode.
        const double scale = 1 + 0.5 * u(rng);
        const thmc::BondProperties<double> b{2e5 * scale, 2e-4 * scale, 0.2 * scale, 2.0 * scale, 5e-5};
        s = Model::create_bond(s, b, 3e9);
      }
      h.states.push_back(s);
    }
  return h;
}

// The host's leapfrog: v_(n+1/2) = v_(n-1/2) + F_n / m dt, x_(n+1) = x_n + v_(n+1/2) dt.
template <class State>
void integrate(Host<State>& h, double dt) {
  for (std::size_t k = 0; k < h.x.size(); ++k) {
    h.v[k] += h.f[k] * (dt / h.m[k]);
    h.w[k] += h.t[k] * (dt / h.inertia[k]);
    h.x[k] += h.v[k] * dt;
  }
}

template <class Model>
bool needs_law(const typename Model::State& s, const Vec& xi, const Vec& xj, double rs) {
  const Vec d = xj - xi;
  const bool touching = thmc::dot(d, d) < rs * rs;
  const bool history = thmc::dot(s.normal, s.normal) != 0;
  return Model::bonded(s) || touching || history;
}

template <class Model>
void scalar_forces(Host<typename Model::State>& h, const thmc::ContactParameters<double>& params, double dt,
                   std::int64_t step) {
  std::fill(h.f.begin(), h.f.end(), Vec{});
  std::fill(h.t.begin(), h.t.end(), Vec{});
  for (std::size_t p = 0; p < h.pairs.size(); ++p) {
    const auto [i, j] = h.pairs[p];
    if (!needs_law<Model>(h.states[p], h.x[i], h.x[j], h.r[i] + h.r[j])) continue;
    const thmc::PairKinematics<double> k{h.x[i], h.x[j], h.v[i], h.v[j], h.w[i], h.w[j], h.r[i], h.r[j]};
    const auto res = Model::step(params, h.states[p], k, dt, step);
    if (thmc::bond_event<Model>(h.states[p], res.state).broke) h.broken.emplace_back(step, p);
    h.states[p] = res.state;
    h.f[i] += res.forces.force_i;
    h.f[j] -= res.forces.force_i;
    h.t[i] += res.forces.torque_i;
    h.t[j] += res.forces.torque_j;
  }
}

template <class Batcher, class SphereArrays, class Model>
void batched_forces(Host<typename Model::State>& h, const SphereArrays& spheres,
                    const thmc::ContactParameters<double>& params, double dt, std::int64_t step) {
  using State = typename Model::State;
  const typename Model::Parameters law_params = params;  // the law's own (bond-free: no bond group)
  std::fill(h.f.begin(), h.f.end(), Vec{});
  std::fill(h.t.begin(), h.t.end(), Vec{});
  Batcher batcher(spheres, dt, step);
  auto sink = [&](const typename Batcher::Contact& c, const State& state, const thmc::ContactForces<double>& fc,
                  bool broke) {
    // The host's slot still holds the state before the step (bond_event needs both).
    EXPECT_EQ(broke, thmc::bond_event<Model>(h.states[c.tag], state).broke);
    if (broke) h.broken.emplace_back(step, c.tag);
    h.states[c.tag] = state;
    h.f[c.i] += fc.force_i;
    h.f[c.j] -= fc.force_i;
    h.t[c.i] += fc.torque_i;
    h.t[c.j] += fc.torque_j;
  };
  for (std::size_t p = 0; p < h.pairs.size(); ++p) {
    const auto [i, j] = h.pairs[p];
    if (!needs_law<Model>(h.states[p], h.x[i], h.x[j], h.r[i] + h.r[j])) continue;
    batcher.add(law_params, i, j, h.states[p], p, sink);
  }
  batcher.flush(sink);
  EXPECT_EQ(batcher.pending(), 0u);
}

double relative(const Vec& a, const Vec& b, double scale) { return thmc::norm(a - b) / scale; }

// Runs the two hosts side by side; returns the number of bonds that broke.
template <unsigned Features, class Abi, bool Interleaved>
std::size_t run_hosts(const char* label, int steps) {
  using Batch = thmc::batch::ContactBatch<double, Features, Abi>;
  using Model = typename Batch::Model;
  using SphereArrays = std::conditional_t<Interleaved, typename Batch::InterleavedSpheres, typename Batch::Spheres>;
  using Batcher = thmc::batch::PairBatcher<double, Features, Abi, SphereArrays>;
  thmc::ContactParameters<double> params{};
  Host<typename Model::State> a = make_cluster<Model>(7), b = make_cluster<Model>(7);
  const double dt = 2e-8;
  std::vector<double> xi, vi, wi;  // the interleaved copies (as a host with double** arrays keeps them)
  std::size_t mismatches = 0, differing_bits = 0;
  double worst = 0;
  for (int step = 0; step < steps; ++step) {
    scalar_forces<Model>(a, params, dt, step);
    if constexpr (Interleaved) {
      const auto flat = [](const std::vector<Vec>& from, std::vector<double>& to) {
        to.resize(3 * from.size());
        for (std::size_t k = 0; k < from.size(); ++k) {
          to[3 * k] = from[k].x;
          to[3 * k + 1] = from[k].y;
          to[3 * k + 2] = from[k].z;
        }
      };
      flat(b.x, xi);
      flat(b.v, vi);
      flat(b.w, wi);
      batched_forces<Batcher, SphereArrays, Model>(b, SphereArrays{xi.data(), vi.data(), wi.data(), b.r.data()}, params,
                                                   dt, step);
    } else {
      batched_forces<Batcher, SphereArrays, Model>(b, SphereArrays{b.x.data(), b.v.data(), b.w.data(), b.r.data()},
                                                   params, dt, step);
    }
    double fscale = 1e-30, tscale = 1e-30;
    for (std::size_t k = 0; k < a.f.size(); ++k) {
      fscale = std::max(fscale, thmc::norm(a.f[k]));
      tscale = std::max(tscale, thmc::norm(a.t[k]));
    }
    for (std::size_t k = 0; k < a.f.size(); ++k) {
      const double e = std::max(relative(a.f[k], b.f[k], fscale), relative(a.t[k], b.t[k], tscale));
      worst = std::max(worst, e);
      differing_bits += std::memcmp(&a.f[k], &b.f[k], sizeof(Vec)) != 0 || std::memcmp(&a.t[k], &b.t[k], sizeof(Vec)) != 0;
      if (e > 1e-12 && mismatches++ < 5)
        ADD_FAILURE() << label << ": step " << step << ", sphere " << k << ": force or torque differs by " << e;
    }
    for (std::size_t p = 0; p < a.states.size(); ++p)
      differing_bits += std::memcmp(&a.states[p], &b.states[p], sizeof(a.states[p])) != 0;
    integrate(a, dt);
    integrate(b, dt);
  }
  EXPECT_EQ(a.broken, b.broken) << label << ": bonds broke at other steps";
  if (kExact) {
    EXPECT_EQ(differing_bits, 0u) << label << ": forces, torques or states not bit-identical";
  }
  std::printf("%s: W = %zu, %zu spheres, %zu pairs, %d steps, %zu bonds broke; worst relative difference %.3g, "
              "%zu values not bit-identical\n",
              label, Batch::width, a.x.size(), a.pairs.size(), steps, a.broken.size(), worst, differing_bits);
  return a.broken.size();
}

constexpr int kSteps = 1500;

TEST(PairBatcher, BondedClusterSameAsScalarHost) {
  const std::size_t broke =
      run_hosts<thmc::feature::full, simd::native_abi<double>, false>("full, native width", kSteps);
  EXPECT_GT(broke, 10u) << "the run must break bonds to test the breakage path";
}
TEST(PairBatcher, InterleavedSphereArrays) {
  run_hosts<thmc::feature::full, simd::native_abi<double>, true>("full, interleaved", kSteps);
}
TEST(PairBatcher, EightLanesAndOneLane) {
  run_hosts<thmc::feature::full, simd::fixed_abi<double, 8>, false>("full, 8 lanes", kSteps);
  run_hosts<thmc::feature::full, simd::scalar_abi, false>("full, 1 lane", kSteps / 3);
  run_hosts<thmc::feature::full, simd::fixed_abi<double, 1>, false>("full, 1 fixed-size lane", kSteps / 3);
}
TEST(PairBatcher, ParticleOnlyComposition) {
  run_hosts<thmc::feature::particle_only, simd::native_abi<double>, false>("particle only", kSteps);
}

// One sphere in every lane of a batch (a hub with more neighbours than lanes): each contribution
// reaches it in turn, as in the scalar loop.
TEST(PairBatcher, OneSphereInEveryLane) {
  using Batch = thmc::batch::ContactBatch<double, thmc::feature::full>;
  using Model = Batch::Model;
  using Batcher = thmc::batch::PairBatcher<double, thmc::feature::full>;
  const std::size_t spokes = 3 * Batch::width + 1;
  std::vector<Vec> x{Vec{}}, v{Vec{}}, w{Vec{0, 0, 100}};
  std::vector<double> r{1e-4};
  for (std::size_t k = 0; k < spokes; ++k) {
    const double a = 2 * 3.14159265358979 * double(k) / double(spokes), c = std::cos(a), s = std::sin(a);
    x.push_back(Vec{c, s, 0.1 * s} * 1.99e-4);
    v.push_back(Vec{-s, c, 0} * 1e-3);
    w.push_back(Vec{0, 0, -50});
    r.push_back(1e-4);
  }
  thmc::ContactParameters<double> params{};
  std::vector<Model::State> states(spokes);
  Vec f_scalar{}, t_scalar{};
  for (std::size_t k = 0; k < spokes; ++k) {
    const thmc::PairKinematics<double> kin{x[0], x[k + 1], v[0], v[k + 1], w[0], w[k + 1], r[0], r[k + 1]};
    const auto res = Model::step(params, states[k], kin, 1e-8, 0);
    f_scalar += res.forces.force_i;
    t_scalar += res.forces.torque_i;
  }
  Vec f_batch{}, t_batch{};
  std::size_t calls = 0;
  Batcher batcher(Batch::Spheres{x.data(), v.data(), w.data(), r.data()}, 1e-8, 0);
  auto sink = [&](const Batcher::Contact& c, const Model::State&, const thmc::ContactForces<double>& fc, bool) {
    EXPECT_EQ(c.i, 0u);
    EXPECT_EQ(c.tag + 1, c.j);
    EXPECT_EQ(c.tag, calls++) << "the sink runs in the order of add()";
    f_batch += fc.force_i;
    t_batch += fc.torque_i;
  };
  for (std::size_t k = 0; k < spokes; ++k) batcher.add(params, 0, std::uint32_t(k + 1), states[k], k, sink);
  EXPECT_EQ(batcher.pending(), spokes % Batch::width);
  batcher.flush(sink);
  EXPECT_EQ(calls, spokes);
  EXPECT_GT(thmc::norm(f_scalar), 0.0);
  EXPECT_LE(relative(f_scalar, f_batch, thmc::norm(f_scalar)), kExact ? 0.0 : 1e-13);
  EXPECT_LE(relative(t_scalar, t_batch, thmc::norm(t_scalar)), kExact ? 0.0 : 1e-13);
}

// Contacts with other parameters (another type pair) in the queue: the pending ones run first with
// their own parameters.
TEST(PairBatcher, ParametersChangeRunsThePendingContactsFirst) {
  using Batch = thmc::batch::ContactBatch<double, thmc::feature::full>;
  using Model = Batch::Model;
  using Batcher = thmc::batch::PairBatcher<double, thmc::feature::full>;
  std::vector<Vec> x{Vec{}, Vec{1.9e-4, 0, 0}}, v{Vec{}, Vec{-1e-3, 0, 0}}, w{Vec{}, Vec{}};
  std::vector<double> r{1e-4, 1e-4};
  thmc::ContactParameters<double> soft{}, stiff{};
  stiff.particle.youngs_modulus = 4 * soft.particle.youngs_modulus;
  const thmc::PairKinematics<double> kin{x[0], x[1], v[0], v[1], w[0], w[1], r[0], r[1]};
  const double expected[2] = {Model::step(soft, Model::State{}, kin, 1e-8, 0).forces.force_i.x,
                              Model::step(stiff, Model::State{}, kin, 1e-8, 0).forces.force_i.x};
  ASSERT_NE(expected[0], expected[1]);
  std::vector<double> got(2, 0.0);
  Batcher batcher(Batch::Spheres{x.data(), v.data(), w.data(), r.data()}, 1e-8, 0);
  auto sink = [&](const Batcher::Contact& c, const Model::State&, const thmc::ContactForces<double>& fc, bool) {
    got[c.tag] = fc.force_i.x;
  };
  batcher.add(soft, 0, 1, Model::State{}, 0, sink);
  batcher.add(stiff, 0, 1, Model::State{}, 1, sink);
  EXPECT_EQ(got[0], expected[0]) << "the soft contact ran when the stiff one arrived";
  batcher.flush(sink);
  EXPECT_EQ(got[1], expected[1]);
}

}  // namespace
