// thmc Python bindings: the plain C++ loop of the speed comparison (bench_loop.cpp).
#pragma once

#include <cstddef>

namespace thmc_py {

struct LoopTiming {
  double best_seconds;  ///< best of the repeats [s]
  double checksum;      ///< keeps the results alive
};

/// out[i] = stability_distance(T[i], P[i], w[i]) (checked or unchecked) for i < n, into a fresh buffer,
/// `repeats` times.
LoopTiming stability_distance_loop(const double* T, const double* P, const double* w, std::ptrdiff_t n,
                                   int normalisation, int repeats, bool checked);

}  // namespace thmc_py
