// Contact-law microbenchmarks: ns per contact update for each compile-time variant, for a batch
// in cache (1e3 contacts) and one streamed from memory (1e6 contacts).
//
// A contact update is what a host does per contact and step: gather the two spheres' kinematics,
// call ContactModel::update (the in-place form of step), and add forces and torques to both spheres.
// items_per_second is contacts per second; counters give bytes of state per contact. The Checked
// variant validates each state and kinematics first (thmc::validate_state, thmc::validate), as a
// host does with input from outside (the Python module's step_batch). The Compact variant keeps
// the states packed (thmc/compact.hpp, as pair thmc's storage float) and unpacks, updates and
// packs each one.
#include <thmc/bond/law.hpp>
#include <thmc/compact.hpp>
#include <thmc/host.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using Real = double;
using V = thmc::Vec3<Real>;

struct Scene {
  std::vector<V> x, v, w, f, t;
  std::vector<Real> r;
  std::vector<std::uint32_t> i, j;
};

// Spheres on a jittered cubic lattice, each with contacts to its +x, +y, +z neighbours
// (3 contacts per sphere, in memory order as a neighbour list built by cells gives them).
Scene make_scene(std::size_t contacts, Real gap) {
  const auto side = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(contacts) / 3.0))) + 1;
  const Real radius = 1e-4, spacing = 2 * radius + gap;
  Scene s;
  std::uint64_t seed = 12345;
  auto jitter = [&seed]() {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<Real>((seed >> 11) * 0x1.0p-53) - Real(0.5);
  };
  for (std::size_t a = 0; a < side; ++a)
    for (std::size_t b = 0; b < side; ++b)
      for (std::size_t c = 0; c < side; ++c) {
        s.x.push_back(V{a * spacing, b * spacing, c * spacing} + V{jitter(), jitter(), jitter()} * Real(1e-8));
        s.v.push_back(V{jitter(), jitter(), jitter()} * Real(1e-3));
        s.w.push_back(V{jitter(), jitter(), jitter()} * Real(10));
        s.r.push_back(radius);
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

enum class Bonds { none, intact, broken };

template <unsigned Features, bool Checked = false, bool Compact = false>
void run(benchmark::State& bm, Real gap, Bonds bonds) {
  using Model = thmc::ContactModel<Real, Features>;
  const auto contacts = static_cast<std::size_t>(bm.range(0));
  Scene s = make_scene(contacts, gap);
  std::vector<typename Model::State> states(contacts);
  if constexpr (Model::has_bond) {
    // Strong bonds (they stay intact under the benchmark's small motions) or broken ones.
    const thmc::BondProperties<Real> b{2e5, 1e-4, 1e3, 1e4, 9e-5};
    for (auto& st : states) {
      if (bonds != Bonds::none) st = Model::create_bond(st, b);
      if (bonds == Bonds::broken) st.bond_status = thmc::BondStatus::broken;
    }
  }
  using Packed = thmc::CompactState<typename Model::State>;
  const std::size_t record = Packed::bytes() / sizeof(double);
  std::vector<double> records(Compact ? contacts * record : 0);
  if constexpr (Compact) {
    for (std::size_t c = 0; c < contacts; ++c) Packed::pack(states[c], &records[c * record]);
    states.clear();
  }
  const thmc::ContactParameters<Real> params{};
  const Real dt = 1e-8;
  std::int64_t step = 0;
  for (auto _ : bm) {
    for (std::size_t c = 0; c < contacts; ++c) {
      const std::uint32_t i = s.i[c], j = s.j[c];
      const thmc::PairKinematics<Real> k{s.x[i], s.x[j], s.v[i], s.v[j], s.w[i], s.w[j], s.r[i], s.r[j]};
      if constexpr (Checked) {
        thmc::validate_state(states[c]);
        thmc::validate(k);
      }
      thmc::ContactForces<Real> out;
      if constexpr (Compact) {
        typename Model::State state = Packed::unpack(&records[c * record]);
        out = Model::update(params, state, k, dt, step);
        Packed::pack(state, &records[c * record]);
      } else {
        out = Model::update(params, states[c], k, dt, step);
      }
      s.f[i] += out.force_i;
      s.f[j] -= out.force_i;
      s.t[i] += out.torque_i;
      s.t[j] += out.torque_j;
    }
    ++step;
    benchmark::ClobberMemory();
  }
  bm.SetItemsProcessed(static_cast<std::int64_t>(bm.iterations() * contacts));
  bm.counters["state_bytes"] = Compact ? Packed::bytes() : sizeof(typename Model::State);
  bm.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(bm.iterations() * contacts), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  if constexpr (Model::has_bond) {
    std::size_t intact = 0;
    if constexpr (Compact)
      for (std::size_t c = 0; c < contacts; ++c) intact += Model::bonded(Packed::unpack(&records[c * record]));
    for (const auto& st : states) intact += Model::bonded(st);
    bm.counters["intact_fraction"] = static_cast<double>(intact) / static_cast<double>(contacts);
  }
}

namespace f = thmc::feature;
// Particle contacts overlap by 1e-7 m; bonded contacts sit 1e-7 m apart (bond part only) unless named Overlap.
void BM_ParticleContact(benchmark::State& bm) { run<f::particle_only>(bm, -1e-7, Bonds::none); }
void BM_ParticleContactNoRollingTwisting(benchmark::State& bm) { run<0>(bm, -1e-7, Bonds::none); }
void BM_BondedContactFull(benchmark::State& bm) { run<f::full>(bm, 1e-7, Bonds::intact); }
void BM_BondedContactFullChecked(benchmark::State& bm) { run<f::full, true>(bm, 1e-7, Bonds::intact); }
void BM_BondedContactFullOverlap(benchmark::State& bm) { run<f::full>(bm, -1e-7, Bonds::intact); }
void BM_BondedContactNoRollingTwisting(benchmark::State& bm) { run<f::bond>(bm, 1e-7, Bonds::intact); }
void BM_BondedContactBroken(benchmark::State& bm) { run<f::full>(bm, -1e-7, Bonds::broken); }
void BM_BondedContactEnvironmentUpdates(benchmark::State& bm) { run<f::all>(bm, 1e-7, Bonds::intact); }
void BM_BondedContactEnvironmentUpdatesCompact(benchmark::State& bm) {
  run<f::all, false, true>(bm, 1e-7, Bonds::intact);
}

#define THMC_CONTACT_BENCH(name) BENCHMARK(name)->Arg(1000)->Arg(1000000)->Unit(benchmark::kMicrosecond)
THMC_CONTACT_BENCH(BM_ParticleContact);
THMC_CONTACT_BENCH(BM_ParticleContactNoRollingTwisting);
THMC_CONTACT_BENCH(BM_BondedContactFull);
THMC_CONTACT_BENCH(BM_BondedContactFullChecked);
THMC_CONTACT_BENCH(BM_BondedContactFullOverlap);
THMC_CONTACT_BENCH(BM_BondedContactNoRollingTwisting);
THMC_CONTACT_BENCH(BM_BondedContactBroken);
THMC_CONTACT_BENCH(BM_BondedContactEnvironmentUpdates);
THMC_CONTACT_BENCH(BM_BondedContactEnvironmentUpdatesCompact);

}  // namespace

BENCHMARK_MAIN();
