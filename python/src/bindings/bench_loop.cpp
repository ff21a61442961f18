// thmc Python bindings: the plain C++ loop that python/bench_stability.py compares the vectorised
// binding with. Its own translation unit (no pybind11), so it is optimised like a host's C++ code.
#include <chrono>
#include <cstddef>
#include <limits>
#include <memory>

#include "bench_loop.hpp"
#include "thmc/hydrate/stability.hpp"

namespace thmc_py {

LoopTiming stability_distance_loop(const double* T, const double* P, const double* w, std::ptrdiff_t n,
                                   int normalisation, int repeats, bool checked) {
  const auto norm = static_cast<thmc::Normalisation>(normalisation);
  LoopTiming timing{std::numeric_limits<double>::infinity(), 0.0};
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<double[]> out(new double[static_cast<std::size_t>(n)]);  // uninitialised, like numpy's
    if (checked) {
      for (std::ptrdiff_t i = 0; i < n; ++i) out[i] = thmc::stability_distance(T[i], P[i], w[i], norm);
    } else {
      for (std::ptrdiff_t i = 0; i < n; ++i) out[i] = thmc::unchecked::stability_distance(T[i], P[i], w[i], norm);
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    timing.best_seconds = elapsed < timing.best_seconds ? elapsed : timing.best_seconds;
    if (n > 0) timing.checksum += out[n / 2];
  }
  return timing;
}

}  // namespace thmc_py
