// Deterministic cost of the batched contact law (thmc/batch.hpp) beside the scalar one, for
// callgrind (as instruction_count.cpp):
//   valgrind --tool=callgrind --callgrind-out-file=/dev/null ./thmc_batch_instruction_count <variant> <path> [steps]
// path: scalar (ContactModel::update per contact), kernel (ContactBatch::update on SoA state and
// kinematics blocks), aos (ContactBatch::update over the AoS arrays: load, step, store), or setup
// (steps = 0). Subtract the setup count and divide by the updates printed.
// thmc_batch_instruction_count_energy runs the same with the energy budget compiled in.
#include <thmc/batch.hpp>
#include <thmc/bond.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "energy_variant.hpp"

namespace {

enum class Path { scalar, kernel, aos };

using thmc_bench::consume;
constexpr unsigned kExtra = thmc_bench::extra_features;

template <unsigned F>
double run(Path path, int contacts, int steps, double gap, thmc::BondStatus status) {
  using B = thmc::batch::ContactBatch<double, F | kExtra>;
  using M = typename B::Model;
  const auto n = static_cast<std::size_t>(contacts);
  std::vector<typename M::State> st(n);
  std::vector<thmc::PairKinematics<double>> k(n);
  std::vector<typename M::Forces> f(n);
  for (std::size_t c = 0; c < n; ++c) {
    k[c] = {{0, 0, 0}, {2e-4 + gap, 1e-9 * static_cast<double>(c), 0}, {1e-3, 0, 0}, {0, 1e-3, 0},
            {1, 2, 3},  {3, 2, 1}, 1e-4, 1e-4};
    if constexpr (M::has_bond) {
      if (status != thmc::BondStatus::none) st[c] = M::create_bond(st[c], {2e5, 1e-4, 1e3, 1e4, 9e-5});
      if (status == thmc::BondStatus::broken) st[c].bond_status = thmc::BondStatus::broken;
    }
  }
  const std::size_t blocks = (n + B::width - 1) / B::width;
  std::vector<typename B::StateBlock> sb(blocks);
  std::vector<typename B::KinematicsBlock> kb(blocks);
  std::vector<typename B::ForcesBlock> fb(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t first = b * B::width;
    B::load(sb[b], kb[b], st.data() + first, k.data() + first, std::min(B::width, n - first));
  }
  const thmc::ContactParameters<double> p{};
  double acc = 0;
  for (int s = 0; s < steps; ++s) {
    if (path == Path::scalar) {
      for (std::size_t c = 0; c < n; ++c) acc += consume(M::update(p, st[c], k[c], 1e-8, s));
    } else if (path == Path::kernel) {
      for (std::size_t b = 0; b < blocks; ++b) {
        B::update(p, sb[b], kb[b], 1e-8, s, fb[b]);
        acc += fb[b].force_i.x[0];
      }
    } else {
      B::update(p, st.data(), k.data(), n, 1e-8, s, f.data());
      acc += f[0].force_i.x;
    }
  }
  return acc;
}

}  // namespace

int main(int argc, char** argv) {
  namespace f = thmc::feature;
  using thmc::BondStatus;
  const char* v = argc > 1 ? argv[1] : "";
  const char* how = argc > 2 ? argv[2] : "";
  const Path path = !std::strcmp(how, "kernel") ? Path::kernel : !std::strcmp(how, "aos") ? Path::aos : Path::scalar;
  const bool setup = !std::strcmp(how, "setup");
  const int contacts = 1000, steps = setup ? 0 : argc > 3 ? std::atoi(argv[3]) : 100;
  double a = 0;
  if (!std::strcmp(v, "particle")) a = run<f::particle_only>(path, contacts, steps, -1e-7, BondStatus::none);
  else if (!std::strcmp(v, "bonded")) a = run<f::full>(path, contacts, steps, 1e-7, BondStatus::intact);
  else if (!std::strcmp(v, "bonded-overlap")) a = run<f::full>(path, contacts, steps, -1e-7, BondStatus::intact);
  else if (!std::strcmp(v, "broken-overlap")) a = run<f::full>(path, contacts, steps, -1e-7, BondStatus::broken);
  else {
    std::fprintf(stderr, "usage: %s particle|bonded|bonded-overlap|broken-overlap scalar|kernel|aos|setup [steps]\n",
                 argv[0]);
    return 2;
  }
  std::printf("%s %s: %d updates, W = %zu (checksum %g)\n", v, how, contacts * steps,
              thmc::batch::ContactBatch<double>::width, a);
  return 0;
}
