// pair thmc: command thmc/replay (thmc_replay.h). The library's kernels on the pair's own contacts,
// outside LAMMPS's data structures: what the contact loop would cost with nothing but the kernel,
// its gather from the atom arrays and its scatter of forces and torques.
#include <algorithm>
#include <cstring>
#include <cstdint>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history_thmc.h"
#include "neigh_list.h"
#include "pair_thmc.h"
#include "pair_thmc_internal.h"
#include "thmc_lammps_compat.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::pair_thmc_detail;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

PairThmc::ReplayTimes PairThmc::replay(int repeats) {
  if (!list || !fix_history) error->all(FLERR, "thmc/replay: no neighbor list yet (run first)");
  // The contacts the loop hands to the kernel (needs_kernel, which changes nothing without a
  // commit), in the list's order, with their stored states.
  std::vector<State> before;
  std::vector<std::uint32_t> first, second;
  std::vector<const thmc::ContactParameters<double> *> params;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius;
  for_each_listed_slot(list, fix_history, slot_doubles(), [&](int i, int j, double *slot, int *touch) {
    const bool stepped = compact_storage ? needs_kernel<true>(i, j, slot, touch, false)
                                         : needs_kernel<false>(i, j, slot, touch, false);
    if (!stepped) return;
    before.push_back(load_state(slot));
    first.push_back(static_cast<std::uint32_t>(i));
    second.push_back(static_cast<std::uint32_t>(j));
    params.push_back(&pair_coeffs(atom->type[i], atom->type[j]).contact);
  });
  const std::size_t n = before.size();
  if (static_cast<long long>(n) != last_stepped)
    error->one(FLERR, fmt::format("thmc/replay: {} contacts to step now, the last evaluation stepped {}: the atoms "
                                  "moved since (replay right after a run)",
                                  n, last_stepped));
  const int nall = atom->nlocal + atom->nghost;
  std::vector<State> after(n);
  std::vector<double> force(3 * static_cast<std::size_t>(nall)), torque(force.size());
  const auto add = [&](std::uint32_t i, std::uint32_t j, const thmc::ContactForces<double> &f) {
    double *fi = &force[3 * i], *fj = &force[3 * j], *ti = &torque[3 * i], *tj = &torque[3 * j];
    fi[0] += f.force_i.x; fi[1] += f.force_i.y; fi[2] += f.force_i.z;
    fj[0] -= f.force_i.x; fj[1] -= f.force_i.y; fj[2] -= f.force_i.z;
    ti[0] += f.torque_i.x; ti[1] += f.torque_i.y; ti[2] += f.torque_i.z;
    tj[0] += f.torque_j.x; tj[1] += f.torque_j.y; tj[2] += f.torque_j.z;
  };
  const std::int64_t step = static_cast<std::int64_t>(update->ntimestep);
  // Seconds of one pass of `pass` over the contacts (force and torque sums zeroed beforehand, not timed).
  const auto timed = [&](auto &&pass) {
    std::fill(force.begin(), force.end(), 0.0);
    std::fill(torque.begin(), torque.end(), 0.0);
    const double start = MPI_Wtime();
    pass();
    return MPI_Wtime() - start;
  };
  const auto batch_pass = [&] {
    Batcher batcher({x[0], v[0], omega[0], radius}, dt, step);
    const auto sink = [&](const Batcher::Contact &c, const State &next, const Model::Forces &f, bool) {
      after[c.tag] = next;
      add(c.i, c.j, f);
    };
    for (std::size_t k = 0; k < n; ++k) batcher.add(*params[k], first[k], second[k], before[k], k, sink);
    batcher.flush(sink);
  };
  const auto scalar_pass = [&] {
    for (std::size_t k = 0; k < n; ++k) {
      const int i = static_cast<int>(first[k]), j = static_cast<int>(second[k]);
      const thmc::PairKinematics<double> kin{vec(x[i]), vec(x[j]), vec(v[i]), vec(v[j]), vec(omega[i]),
                                             vec(omega[j]), radius[i], radius[j]};
      const Model::StepResult r = Model::step(*params[k], before[k], kin, dt, step);
      after[k] = r.state;
      add(first[k], second[k], r.forces);
    }
  };
  std::vector<double> batch_s, scalar_s;
  for (int r = 0; r < repeats; ++r) {  // interleaved
    batch_s.push_back(timed(batch_pass));
    scalar_s.push_back(timed(scalar_pass));
  }
  return {static_cast<double>(n), median(batch_s), median(scalar_s)};
}
