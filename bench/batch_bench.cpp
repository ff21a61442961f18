// Batched contact law (thmc/batch.hpp) microbenchmarks, in the thmc_contact_bench binary beside
// the scalar ones of contact_bench.cpp: the same scene (spheres on a jittered cubic lattice,
// 3 contacts per sphere, in neighbour-list order) and the same host work per contact (gather both
// spheres' kinematics, update the contact, add forces and torques to both spheres), with the
// states kept in structure-of-arrays blocks of W contacts. items_per_second is contacts per
// second. (Scattering forces lane by lane is what lets one sphere appear twice in a block.) Each benchmark also times the scalar loop (ContactModel::update on AoS states) on the
// same scene in the same run and reports scalar_ns_per_contact and batch_over_scalar (the ratio
// of the two CPU times per contact, < 1 when the batch is faster).
#include <thmc/batch.hpp>
#include <thmc/bond/law.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdint>
#include <vector>

namespace {

// CPU time of this thread (ns): on a shared machine, wall time also counts other work.
double thread_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

template <class Real>
struct BatchScene {
  using V = thmc::Vec3<Real>;
  std::vector<V> x, v, w, f, t;
  std::vector<Real> r;
  std::vector<std::uint32_t> i, j;
};

// Spheres on a jittered cubic lattice, contacts to the +x, +y, +z neighbours (as contact_bench.cpp).
template <class Real>
BatchScene<Real> batch_scene(std::size_t contacts, double gap) {
  using V = thmc::Vec3<Real>;
  const auto side = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(contacts) / 3.0))) + 1;
  const double radius = 1e-4, spacing = 2 * radius + gap;
  BatchScene<Real> s;
  std::uint64_t seed = 12345;
  auto jitter = [&seed]() {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) * 0x1.0p-53 - 0.5;
  };
  auto vec = [](double a, double b, double c) { return V{static_cast<Real>(a), static_cast<Real>(b), static_cast<Real>(c)}; };
  for (std::size_t a = 0; a < side; ++a)
    for (std::size_t b = 0; b < side; ++b)
      for (std::size_t c = 0; c < side; ++c) {
        s.x.push_back(vec(a * spacing + jitter() * 1e-8, b * spacing + jitter() * 1e-8, c * spacing + jitter() * 1e-8));
        s.v.push_back(vec(jitter() * 1e-3, jitter() * 1e-3, jitter() * 1e-3));
        s.w.push_back(vec(jitter() * 10, jitter() * 10, jitter() * 10));
        s.r.push_back(static_cast<Real>(radius));
      }
  auto id = [side](std::size_t a, std::size_t b, std::size_t c) {
    return static_cast<std::uint32_t>((a * side + b) * side + c);
  };
  for (std::size_t a = 0; a + 1 < side && s.i.size() < contacts; ++a)
    for (std::size_t b = 0; b + 1 < side && s.i.size() < contacts; ++b)
      for (std::size_t c = 0; c + 1 < side && s.i.size() < contacts; ++c)
        for (const auto& n : {id(a + 1, b, c), id(a, b + 1, c), id(a, b, c + 1)}) {
          if (s.i.size() == contacts) break;
          s.i.push_back(id(a, b, c));
          s.j.push_back(n);
        }
  s.f.assign(s.x.size(), V{});
  s.t.assign(s.x.size(), V{});
  return s;
}

enum class BatchBonds { none, intact, broken };

template <class Model>
std::vector<typename Model::State> initial_states(std::size_t contacts, BatchBonds bonds) {
  using Real = decltype(Model::State::gap);
  std::vector<typename Model::State> states(contacts);
  if constexpr (Model::has_bond) {
    const thmc::BondProperties<Real> b{Real(2e5), Real(1e-4), Real(1e3), Real(1e4), Real(9e-5)};
    for (auto& st : states) {
      if (bonds != BatchBonds::none) st = Model::create_bond(st, b);
      if (bonds == BatchBonds::broken) st.bond_status = thmc::BondStatus::broken;
    }
  }
  return states;
}

// One step of the scalar host loop (contact_bench.cpp's).
template <class Model, class Real>
void scalar_step(BatchScene<Real>& s, std::vector<typename Model::State>& states,
                 const typename Model::Parameters& params, Real dt, std::int64_t step) {
  for (std::size_t c = 0; c < states.size(); ++c) {
    const std::uint32_t i = s.i[c], j = s.j[c];
    const thmc::PairKinematics<Real> k{s.x[i], s.x[j], s.v[i], s.v[j], s.w[i], s.w[j], s.r[i], s.r[j]};
    const thmc::ContactForces<Real> out = Model::update(params, states[c], k, dt, step);
    s.f[i] += out.force_i;
    s.f[j] -= out.force_i;
    s.t[i] += out.torque_i;
    s.t[j] += out.torque_j;
  }
}

// One step of the batched host loop: per block of W contacts, gather the kinematics from the
// sphere arrays into the lanes, update the block's states, scatter forces and torques (the
// remainder block's padding lanes are not scattered).
template <class Batch, class Real>
void batch_step(BatchScene<Real>& s, std::vector<typename Batch::StateBlock>& blocks, std::size_t contacts,
                const typename Batch::Parameters& params, Real dt, std::int64_t step) {
  constexpr std::size_t W = Batch::width;
  const typename Batch::Spheres spheres{s.x.data(), s.v.data(), s.w.data(), s.r.data()};
  typename Batch::ForcesBlock out;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::size_t first = b * W, count = std::min(W, contacts - first);
    Batch::update(params, blocks[b], spheres, s.i.data() + first, s.j.data() + first, count, dt, step, out);
    for (std::size_t l = 0; l < count; ++l) {
      const std::uint32_t i = s.i[first + l], j = s.j[first + l];
      const thmc::ContactForces<Real> f = Batch::get_lane(out, l);
      s.f[i] += f.force_i;
      s.f[j] -= f.force_i;
      s.t[i] += f.torque_i;
      s.t[j] += f.torque_j;
    }
  }
}

template <class Real, unsigned Features>
void run_batch(benchmark::State& bm, double gap, BatchBonds bonds) {
  using Batch = thmc::batch::ContactBatch<Real, Features>;
  using Model = typename Batch::Model;
  const auto contacts = static_cast<std::size_t>(bm.range(0));
  const std::size_t W = Batch::width;
  BatchScene<Real> s = batch_scene<Real>(contacts, gap);
  const std::vector<typename Model::State> states0 = initial_states<Model>(contacts, bonds);
  std::vector<typename Batch::StateBlock> blocks((contacts + W - 1) / W);
  for (std::size_t c = 0; c < contacts; ++c) Batch::set_lane(blocks[c / W], c % W, states0[c]);
  for (std::size_t c = contacts; c < blocks.size() * W; ++c) Batch::set_lane(blocks[c / W], c % W, states0[0]);
  const typename Model::Parameters params{};
  const Real dt = Real(1e-8);

  // The scalar loop on the same scene, timed here (fastest of 3 rounds of >= 20 ms).
  std::vector<typename Model::State> states = states0;
  std::int64_t step = 0;
  double scalar_ns = 1e300;
  for (int round = 0; round < 3; ++round) {
    std::size_t reps = 0;
    const double t0 = thread_ns();
    double elapsed = 0;
    do {
      scalar_step<Model>(s, states, params, dt, step++);
      ++reps;
      elapsed = thread_ns() - t0;
    } while (elapsed < 2e7);
    scalar_ns = std::min(scalar_ns, elapsed / static_cast<double>(reps * contacts));
  }

  step = 0;
  std::size_t reps = 0;
  const double t0 = thread_ns();
  for (auto _ : bm) {
    batch_step<Batch>(s, blocks, contacts, params, dt, step++);
    ++reps;
    benchmark::ClobberMemory();
  }
  const double batch_ns = (thread_ns() - t0) / static_cast<double>(reps * contacts);
  bm.SetItemsProcessed(static_cast<std::int64_t>(bm.iterations() * contacts));
  bm.counters["lanes"] = static_cast<double>(W);
  bm.counters["state_bytes"] = sizeof(typename Batch::StateBlock) / static_cast<double>(W);
  bm.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(bm.iterations() * contacts), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bm.counters["scalar_ns_per_contact"] = scalar_ns;
  bm.counters["batch_over_scalar"] = batch_ns / scalar_ns;
  if constexpr (Model::has_bond) {
    std::size_t intact = 0;
    for (std::size_t c = 0; c < contacts; ++c)
      intact += blocks[c / W].bond_status[c % W] == thmc::BondStatus::intact;
    bm.counters["intact_fraction"] = static_cast<double>(intact) / static_cast<double>(contacts);
  }
}

// The kernel alone: states and kinematics already in SoA blocks (no gather, no scatter), the floor
// of what a host that keeps its kinematics blocked would pay.
template <class Real, unsigned Features>
void run_kernel(benchmark::State& bm, double gap, BatchBonds bonds) {
  using Batch = thmc::batch::ContactBatch<Real, Features>;
  using Model = typename Batch::Model;
  const auto contacts = static_cast<std::size_t>(bm.range(0));
  const std::size_t W = Batch::width, n_blocks = (contacts + W - 1) / W;
  BatchScene<Real> s = batch_scene<Real>(contacts, gap);
  const std::vector<typename Model::State> states0 = initial_states<Model>(contacts, bonds);
  std::vector<typename Batch::StateBlock> blocks(n_blocks);
  std::vector<typename Batch::KinematicsBlock> kin(n_blocks);
  std::vector<typename Batch::ForcesBlock> out(n_blocks);
  for (std::size_t c = 0; c < n_blocks * W; ++c) {
    const std::size_t k = c < contacts ? c : 0;
    const std::uint32_t i = s.i[k], j = s.j[k];
    Batch::set_lane(blocks[c / W], c % W, states0[k]);
    Batch::set_lane(kin[c / W], c % W, {s.x[i], s.x[j], s.v[i], s.v[j], s.w[i], s.w[j], s.r[i], s.r[j]});
  }
  const typename Model::Parameters params{};
  std::int64_t step = 0;
  for (auto _ : bm) {
    for (std::size_t b = 0; b < n_blocks; ++b) Batch::update(params, blocks[b], kin[b], Real(1e-8), step, out[b]);
    ++step;
    benchmark::ClobberMemory();
  }
  bm.SetItemsProcessed(static_cast<std::int64_t>(bm.iterations() * contacts));
  bm.counters["lanes"] = static_cast<double>(W);
  bm.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(bm.iterations() * contacts), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

namespace f = thmc::feature;
void BM_ParticleContactBatchKernel(benchmark::State& bm) { run_kernel<double, f::particle_only>(bm, -1e-7, BatchBonds::none); }
void BM_BondedContactFullBatchKernel(benchmark::State& bm) { run_kernel<double, f::full>(bm, 1e-7, BatchBonds::intact); }
void BM_BondedContactFullBatchKernelFloat(benchmark::State& bm) { run_kernel<float, f::full>(bm, 1e-7, BatchBonds::intact); }
void BM_ParticleContactBatch(benchmark::State& bm) { run_batch<double, f::particle_only>(bm, -1e-7, BatchBonds::none); }
void BM_ParticleContactNoRollingTwistingBatch(benchmark::State& bm) { run_batch<double, 0>(bm, -1e-7, BatchBonds::none); }
void BM_BondedContactFullBatch(benchmark::State& bm) { run_batch<double, f::full>(bm, 1e-7, BatchBonds::intact); }
void BM_BondedContactFullOverlapBatch(benchmark::State& bm) { run_batch<double, f::full>(bm, -1e-7, BatchBonds::intact); }
void BM_BondedContactBrokenBatch(benchmark::State& bm) { run_batch<double, f::full>(bm, -1e-7, BatchBonds::broken); }
void BM_ParticleContactBatchFloat(benchmark::State& bm) { run_batch<float, f::particle_only>(bm, -1e-7, BatchBonds::none); }
void BM_BondedContactFullBatchFloat(benchmark::State& bm) { run_batch<float, f::full>(bm, 1e-7, BatchBonds::intact); }

#define THMC_BATCH_BENCH(name) BENCHMARK(name)->Arg(1000)->Arg(1000000)->Unit(benchmark::kMicrosecond)
THMC_BATCH_BENCH(BM_ParticleContactBatch);
THMC_BATCH_BENCH(BM_ParticleContactNoRollingTwistingBatch);
THMC_BATCH_BENCH(BM_BondedContactFullBatch);
THMC_BATCH_BENCH(BM_BondedContactFullOverlapBatch);
THMC_BATCH_BENCH(BM_BondedContactBrokenBatch);
THMC_BATCH_BENCH(BM_ParticleContactBatchFloat);
THMC_BATCH_BENCH(BM_BondedContactFullBatchFloat);
THMC_BATCH_BENCH(BM_ParticleContactBatchKernel);
THMC_BATCH_BENCH(BM_BondedContactFullBatchKernel);
THMC_BATCH_BENCH(BM_BondedContactFullBatchKernelFloat);

}  // namespace
