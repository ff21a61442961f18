// Deterministic cost measure of one contact update per model variant: run it under
//   valgrind --tool=callgrind ./thmc_instruction_count <variant>
// and divide the instruction count by the updates (printed). Timings on a shared machine are
// noisy; instruction counts are not (same binary, same input, same count).
// thmc_instruction_count_energy runs the same with the energy budget compiled in.
#include <thmc/bond.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "energy_variant.hpp"

namespace {

using thmc_bench::consume;
constexpr unsigned kExtra = thmc_bench::extra_features;

template <unsigned F>
double run(int contacts, int steps, double gap, thmc::BondStatus status) {
  using M = thmc::ContactModel<double, F | kExtra>;
  std::vector<typename M::State> st(static_cast<std::size_t>(contacts));
  std::vector<thmc::PairKinematics<double>> k(static_cast<std::size_t>(contacts));
  for (int c = 0; c < contacts; ++c) {
    k[c] = {{0, 0, 0}, {2e-4 + gap, 1e-9 * c, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}, {1, 2, 3}, {3, 2, 1}, 1e-4, 1e-4};
    if constexpr (M::has_bond) {
      if (status != thmc::BondStatus::none) st[c] = M::create_bond(st[c], {2e5, 1e-4, 1e3, 1e4, 9e-5});
      if (status == thmc::BondStatus::broken) st[c].bond_status = thmc::BondStatus::broken;
    }
  }
  const thmc::ContactParameters<double> p{};
  double acc = 0;
  for (int s = 0; s < steps; ++s)
    for (int c = 0; c < contacts; ++c) acc += consume(M::update(p, st[c], k[c], 1e-8, s));
  return acc;
}

}  // namespace

int main(int argc, char** argv) {
  namespace f = thmc::feature;
  using thmc::BondStatus;
  const char* v = argc > 1 ? argv[1] : "";
  const int contacts = 1000, steps = argc > 2 ? std::atoi(argv[2]) : 100;
  double a = 0;
  if (!std::strcmp(v, "particle")) a = run<f::particle_only>(contacts, steps, -1e-7, BondStatus::none);
  else if (!std::strcmp(v, "particle-no-rolling-twisting")) a = run<0>(contacts, steps, -1e-7, BondStatus::none);
  else if (!std::strcmp(v, "bonded")) a = run<f::full>(contacts, steps, 1e-7, BondStatus::intact);
  else if (!std::strcmp(v, "bonded-overlap")) a = run<f::full>(contacts, steps, -1e-7, BondStatus::intact);
  else if (!std::strcmp(v, "bonded-no-rolling-twisting")) a = run<f::bond>(contacts, steps, 1e-7, BondStatus::intact);
  else if (!std::strcmp(v, "broken-overlap")) a = run<f::full>(contacts, steps, -1e-7, BondStatus::broken);
  else if (!std::strcmp(v, "bonded-environment-updates")) a = run<f::all>(contacts, steps, 1e-7, BondStatus::intact);
  else if (!std::strcmp(v, "setup")) a = run<f::all>(contacts, 0, 1e-7, BondStatus::intact);
  else {
    std::fprintf(stderr, "usage: %s particle|particle-no-rolling-twisting|bonded|bonded-overlap|"
                         "bonded-no-rolling-twisting|broken-overlap|bonded-environment-updates|setup [steps]\n", argv[0]);
    return 2;
  }
  std::printf("%s: %d updates (checksum %g)\n", v, contacts * steps, a);
  return 0;
}
