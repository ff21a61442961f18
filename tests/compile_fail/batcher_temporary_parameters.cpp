// Must NOT compile: a PairBatcher keeps the parameters by address until its batch runs, so a
// temporary (here the full ContactParameters converted for the bond-free law) is refused.
#include <thmc/batch.hpp>

int main() {
  using Batcher = thmc::batch::PairBatcher<double, thmc::feature::particle_only>;
  const thmc::ContactParameters<double> full{};
  const thmc::Vec3<double> x[2] = {{0, 0, 0}, {1.9e-4, 0, 0}}, zero[2] = {};
  const double r[2] = {1e-4, 1e-4};
  Batcher batcher(Batcher::Batch::Spheres{x, zero, zero, r}, 1e-8, 0);
  Batcher::State s{};
  batcher.add(full, 0, 1, s, 0, [](const auto&, const auto&, const auto&, bool) {});
  return 0;
}
