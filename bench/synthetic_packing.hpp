// Benchmark input: candidate bond pairs of a loose synthetic packing (void ratio ~1).
#pragma once

#include <thmc/bond/saturation.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace thmc_bench {

struct SyntheticPacking {
  std::vector<thmc::ParticlePair<double>> pairs;
  double void_volume;  ///< m^3, equal to the solid volume (e = 1)
};

/// n pairs of radii 0.08-0.12 mm with gaps from -3 to +7 um (spread over the creation threshold);
/// about 6 contacts per sphere, so each pair end carries 1/3 of a sphere's volume.
inline SyntheticPacking synthetic_packing(std::size_t n, std::uint64_t seed) {
  auto uniform = [&seed]() {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) * 0x1.0p-53;
  };
  SyntheticPacking p{{}, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const double r1 = 1e-4 * (0.8 + 0.4 * uniform()), r2 = 1e-4 * (0.8 + 0.4 * uniform());
    p.pairs.push_back({r1, r2, 1e-5 * (uniform() - 0.3)});
    p.void_volume += 4.0 / 3.0 * 3.14159265358979323846 * r1 * r1 * r1 / 3;
  }
  return p;
}

}  // namespace thmc_bench
