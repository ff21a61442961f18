// Per-call cost of the bond-property functions a host calls at bond creation or when the
// environment changes: L, sigma_t (each solver), bond stiffness, full hydrate properties, and
// the S_MH -> lambda solver.
#include <thmc/bond.hpp>

#include <benchmark/benchmark.h>

#include "synthetic_packing.hpp"

#include <cstdint>
#include <vector>

namespace {

struct Point { double T, P, w; };

std::vector<Point> points() {
  std::vector<Point> v;
  for (int i = 0; i < 256; ++i) v.push_back({270.0 + 0.1 * i, 6e6 + 1e5 * (i % 50), 0.04 * (i % 100)});
  return v;
}

void BM_StabilityDistance(benchmark::State& bm) {
  const auto pts = points();
  const auto norm = static_cast<thmc::Normalisation>(bm.range(0));
  std::size_t i = 0;
  for (auto _ : bm) {
    const Point& p = pts[i++ & 255];
    benchmark::DoNotOptimize(thmc::unchecked::stability_distance(p.T, p.P, p.w, norm));
  }
  bm.SetItemsProcessed(bm.iterations());
}
BENCHMARK(BM_StabilityDistance)->Arg(0)->Arg(1)->Arg(2)->ArgName("normalisation");  // published, exact, geometric

void BM_TensileStrength(benchmark::State& bm) {
  const auto pts = points();
  const auto solver = static_cast<thmc::TensileSolver>(bm.range(0));
  std::size_t i = 0;
  for (auto _ : bm) {
    const Point& p = pts[i++ & 255];
    benchmark::DoNotOptimize(thmc::unchecked::solve_tensile_strength(p.T, p.P, p.w, 30.0,
                                                                     thmc::Normalisation::published, solver));
  }
  bm.SetItemsProcessed(bm.iterations());
}
BENCHMARK(BM_TensileStrength)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->ArgName("solver");  // closed form, Newton, bisection, Brent

void BM_HydrateProperties(benchmark::State& bm) {
  const auto pts = points();
  thmc::HydrateOptions<double> options{};
  options.normalisation = static_cast<thmc::Normalisation>(bm.range(0));
  std::size_t i = 0;
  for (auto _ : bm) {
    const Point& p = pts[i++ & 255];
    benchmark::DoNotOptimize(thmc::unchecked::hydrate_properties(thmc::Environment<double>{p.T, p.P, p.w}, options));
  }
  bm.SetItemsProcessed(bm.iterations());
}
BENCHMARK(BM_HydrateProperties)->Arg(0)->Arg(2)->ArgName("normalisation");  // published, geometric (the default)

void BM_BondStiffness(benchmark::State& bm) {
  // range(0) = r2/r1 in percent: 100 = equal radii (closed form in n, m), else unequal.
  const double r1 = 1e-4, r2 = r1 * static_cast<double>(bm.range(0)) / 100.0;
  std::vector<double> gaps;
  for (int i = 0; i < 256; ++i) gaps.push_back(1e-9 * (i + 1));
  std::size_t i = 0;
  for (auto _ : bm) benchmark::DoNotOptimize(thmc::unchecked::bond_stiffness(3e8, 0.32, r1, r2, gaps[i++ & 255], 0.9, 1e-6));
  bm.SetItemsProcessed(bm.iterations());
}
BENCHMARK(BM_BondStiffness)->Arg(100)->Arg(150)->Arg(500)->ArgName("ratio_percent");

void BM_RadiusMultiplierSolve(benchmark::State& bm) {
  const auto n = static_cast<std::size_t>(bm.range(0));
  const thmc_bench::SyntheticPacking packing = thmc_bench::synthetic_packing(n, 7);
  const auto& pairs = packing.pairs;
  const double solid = packing.void_volume;
  const double target = 0.5 * thmc::unchecked::hydrate_saturation(pairs.begin(), pairs.end(), solid, 1.0, 0.05).saturation;
  int passes = 0;
  for (auto _ : bm) {
    const auto r = thmc::unchecked::solve_radius_multiplier(pairs.begin(), pairs.end(), solid, target, 0.05, 1e-6 * target, 100);
    passes = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  bm.counters["passes"] = passes;
  bm.counters["ns_per_pair_pass"] = benchmark::Counter(static_cast<double>(bm.iterations()) * static_cast<double>(n) * passes,
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RadiusMultiplierSolve)->Arg(1000)->Arg(100000)->ArgName("pairs")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
