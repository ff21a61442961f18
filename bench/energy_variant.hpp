// The two instruction-count programs and their _energy twins (bench/CMakeLists.txt): built with
// THMC_BENCH_ENERGY_BUDGET=1, every variant runs the law with the energy budget.
#pragma once

#include <thmc/law.hpp>

#ifndef THMC_BENCH_ENERGY_BUDGET
#define THMC_BENCH_ENERGY_BUDGET 0
#endif

namespace thmc_bench {
/// The feature bit the variants add: feature::energy_budget in the _energy programs.
constexpr unsigned extra_features = THMC_BENCH_ENERGY_BUDGET ? thmc::feature::energy_budget : 0u;
/// What a result contributes to the checksum: the force, and the energy when there is one (so
/// that its computation is not dropped as unused).
template <class Forces>
double consume(const Forces& f) {
  if constexpr (THMC_BENCH_ENERGY_BUDGET) return f.force_i.x + f.energy.dissipated() + f.energy.stiffness_change;
  return f.force_i.x;
}
}  // namespace thmc_bench
