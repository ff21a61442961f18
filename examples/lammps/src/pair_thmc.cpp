// pair_style thmc: see pair_thmc.h.
#include "pair_thmc.h"
#include "pair_thmc_internal.h"
#include "thmc_lammps_compat.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>
#include <thmc/keys.hpp>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history_thmc.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"
#include "variable.h"


using namespace LAMMPS_NS;
using namespace LAMMPS_NS::pair_thmc_detail;

PairThmc::PairThmc(LAMMPS *lmp) : Pair(lmp) {
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  beyond_contact = 1;               // bonds act across gaps: keep history of every listed pair
  nondefault_history_transfer = 1;  // the state of (j, i) is not the negated state of (i, j)
  restartinfo = 1;
  single_extra = single_count;
  svector = new double[single_count];
  comm_forward = 3;  // per-atom T, P, w to ghosts before bonds form or follow the environment
  nextra = extra_count;
  pvector = new double[extra_count];
  for (int k = 0; k < extra_count; ++k) pvector[k] = 0.0;
  (*modify->fix_map)["NEIGH_HISTORY/THMC"] = &fix_neigh_history_thmc_creator;
  // Placeholder replaced by fix neigh/history in init_style, so the fix keeps its place in the list.
  fix_dummy = static_cast<FixDummy *>(modify->add_fix("NEIGH_HISTORY_THMC_DUMMY" + std::to_string(instance_me) +
                                                      " all DUMMY"));
}

PairThmc::~PairThmc() {
  if (copymode) return;
  delete[] svector;
  delete[] pvector;
  if (!fix_history)
    modify->delete_fix("NEIGH_HISTORY_THMC_DUMMY" + std::to_string(instance_me));
  else
    modify->delete_fix("NEIGH_HISTORY_THMC" + std::to_string(instance_me));
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  memory->destroy(split_vatom);
  memory->destroy(energy_atom);
}

void PairThmc::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  coeff_stride = n + 1;
  coeffs.assign(static_cast<size_t>((n + 1) * (n + 1)), TypePair{});
  maxrad.assign(static_cast<size_t>(n + 1), 0.0);
}

// ---- the state seen from the other sphere --------------------------------------------------------

// The state seen from the other sphere: the library's descriptors say which fields flip.
PairThmc::State PairThmc::swapped(const State &s) { return thmc::mirrored(s); }

void PairThmc::transfer_history(double *source, double *target) { store_state(target, swapped(load_state(source))); }

PairThmc::State PairThmc::load_state(const double *slot) const {
  return compact_storage ? Slot<true>::load(slot) : Slot<false>::load(slot);
}

void PairThmc::store_state(double *slot, const State &s) const {
  if (compact_storage) Slot<true>::store(slot, s);
  else Slot<false>::store(slot, s);
}

// ---- force computation ---------------------------------------------------------------------------

void PairThmc::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  if (!pending_states.empty()) apply_pending_states();  // thmc/states read: before the first evaluation
  // The setup evaluation at the start of a run is not a time step: forces from the stored state
  // (dt = 0), nothing committed, so split runs and restarts continue like one run.
  const bool commit = update->setupflag == 0;
  const double step_dt = commit ? dt : 0.0;
  const std::int64_t step = static_cast<std::int64_t>(update->ntimestep);

  if (commit) fix_history->changed();
  if (commit && update_every > 0 && update->ntimestep % update_every == 0) update_bonds();
  // Per-atom arrays of this step, rows for the local and ghost atoms, zeroed.
  const auto per_atom = [&](double **&array, int &rows, int columns, const char *name) {
    if (atom->nmax > rows) {
      memory->destroy(array);
      rows = atom->nmax;
      memory->create(array, rows, columns, name);
    }
    const int nall = atom->nlocal + atom->nghost;
    for (int i = 0; i < nall; i++)
      for (int k = 0; k < columns; k++) array[i][k] = 0.0;
  };
  // the bond / grain virial for compute thmc/stress/atom; the energy for compute thmc/energy/atom
  if (vflag_atom) per_atom(split_vatom, split_vatom_rows, split_columns, "pair:thmc_split_vatom");
  if (energy_on) per_atom(energy_atom, energy_atom_rows, energy_columns, "pair:thmc_energy_atom");

  // The contact loop: gather a listed pair, step it with the library's kernel, scatter the result.
  StepSums sums;
  // The bond / grain virial (compute pair thmc 14-25) on the steps LAMMPS tallies energy or virial:
  // those on which compute pair (an energy compute) or a pressure is evaluated; 0 on the others.
  sums.tally_virial = eflag_global || vflag_global;
  if (compact_storage) {
    if (energy_on) step_contacts<EnergyModel, true>(commit, step_dt, step, sums);
    else step_contacts<Model, true>(commit, step_dt, step, sums);
  } else {
    if (energy_on) step_contacts<EnergyModel, false>(commit, step_dt, step, sums);
    else step_contacts<Model, false>(commit, step_dt, step, sums);
  }

  last_stepped = sums.stepped;
  double *extra = sums.extra;
  for (int k = 0; k < 6; ++k) {
    extra[bond_virial + k] = sums.stress.bond[k];
    extra[grain_virial + k] = sums.stress.grain[k];
  }
  for (std::size_t k = 0; k < thmc::BreakageCounts::modes; ++k)
    delta_broken[k] += static_cast<double>(sums.broken.mode(k));
  if (neighbor->ago == 0) fold_counters();  // reneighboring steps are collective: keep the base current

  const double natoms = atom->natoms > 0 ? static_cast<double>(atom->natoms) : 1.0;
  extra[bonded_coordination] = 2.0 * extra[intact_bonds] / natoms;
  extra[total_coordination] = 2.0 * extra[total_coordination] / natoms;
  const double base_share = comm->me == 0 ? 1.0 : 0.0;
  extra[broken_bonds] = 0.0;
  for (std::size_t k = 0; k < thmc::BreakageCounts::modes; ++k) {
    extra[broken_by_mode + k] = base_share * base_broken[k] + delta_broken[k];
    extra[broken_bonds] += extra[broken_by_mode + k];
  }
  for (int k = 0; k < energy_terms; ++k) extra[dissipated_energy + k] = base_share * base_energy[k] + delta_energy[k];
  for (int k = 0; k < extra_count; ++k) pvector[k] = extra[k];
}

template <class M, bool Compact>
void PairThmc::step_contacts(bool commit, double step_dt, std::int64_t step, StepSums &sums) {
  int *type = atom->type;
  const int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstvalue = fix_history->firstvalue;
  const auto energy_of = [](const typename M::Forces &f) -> const thmc::EnergyIncrements<double> * {
    if constexpr (M::has_energy_budget) return &f.energy;
    (void)f;
    return nullptr;
  };
  // Every listed pair (i, j) in the list's order, with its history slot and flag (the stride a
  // constant with storage double).
  const int stride = Compact ? compact_doubles() : state_doubles;
  const auto for_each_listed = [&](auto &&f) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++)
        f(i, jlist[jj] & NEIGHMASK, &firstvalue[i][stride * jj], &firsttouch[i][jj]);
    }
  };
  if (!batch_kernel) {
    for_each_listed([&](int i, int j, double *slot, int *touch) {
      if (!needs_kernel<Compact>(i, j, slot, touch, commit)) return;
      const State old = Slot<Compact>::load(slot);
      double **x = atom->x, **v = atom->v, **omega = atom->omega;
      double *radius = atom->radius;
      const thmc::PairKinematics<double> kin{vec(x[i]), vec(x[j]), vec(v[i]), vec(v[j]), vec(omega[i]), vec(omega[j]),
                                             radius[i], radius[j]};
      const typename M::StepResult r = M::step(pair_coeffs(type[i], type[j]).contact, old, kin, step_dt, step);
      scatter_contact<Compact>({i, j, slot, touch}, r.state, r.forces, commit, sums, energy_of(r.forces));
    });
    return;
  }
  // The same pairs in the same order, W at a time: pending[k] is the k-th queued pair of the batch
  // (the batcher gathers the kinematics from the atom arrays; a state is read from its slot once).
  using Pairs = BatcherOf<M>;
  ListedContact pending[Pairs::width];
  const thmc::ContactParameters<double> *queued_params = nullptr;
  Pairs batcher({atom->x[0], atom->v[0], atom->omega[0], atom->radius}, step_dt, step);
  const auto sink = [&](const typename Pairs::Contact &b, const State &next, const typename M::Forces &forces, bool) {
    scatter_contact<Compact>(pending[b.tag], next, forces, commit, sums, energy_of(forces));
  };
  for_each_listed([&](int i, int j, double *slot, int *touch) {
    const thmc::ContactParameters<double> &params = pair_coeffs(type[i], type[j]).contact;
    if (batcher.pending() > 0 && &params != queued_params) batcher.flush(sink);  // one type pair per batch
    queued_params = &params;
    if (!needs_kernel<Compact>(i, j, slot, touch, commit)) return;
    const std::size_t k = batcher.pending();
    pending[k] = {i, j, slot, touch};
    const State old = Slot<Compact>::load(slot);
    batcher.add(params, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), old, k, sink);
  });
  batcher.flush(sink);
}

template <bool Compact>
bool PairThmc::needs_kernel(int i, int j, double *slot, int *touch, bool commit) {
  // A pair with a bond (intact or broken) is stepped whatever its gap: the step gives the gap.
  if (*touch != 0 && Slot<Compact>::status(slot) != thmc::BondStatus::none) return true;
  // The library's gap: "touching" agrees with the law's to the bit.
  double **x = atom->x;
  double *radius = atom->radius;
  if (thmc::surface_gap(vec(x[i]), vec(x[j]), radius[i], radius[j]) < 0.0) return true;
  // Listed but idle (inside the cutoff and skin, apart, unbonded): no force, and nothing to
  // remember (the library resets the particle history too). A pair whose flag is 0 has an
  // all-zero slot (fix neigh/history fills it so, this clears it so, bonds form with flag 1).
  if (*touch != 0 && commit) {
    *touch = 0;
    Slot<Compact>::clear(slot);
  }
  return false;
}
// The rule for thmc/replay too (pair_thmc_replay.cpp), with commit false.
template bool PairThmc::needs_kernel<false>(int, int, double *, int *, bool);
template bool PairThmc::needs_kernel<true>(int, int, double *, int *, bool);

template <bool Compact>
void PairThmc::scatter_contact(const ListedContact &c, const State &next, const thmc::ContactForces<double> &forces,
                               bool commit, StepSums &sums, const thmc::EnergyIncrements<double> *energy) {
  const int i = c.i, j = c.j;
  // The slot still holds the state before this step.
  const bool was_intact = Slot<Compact>::status(c.slot) == thmc::BondStatus::intact;
  if (was_intact && next.gap > neighbor->skin)
    error->one(FLERR, fmt::format("pair thmc: the gap {} of an intact bond (atoms {} {}) exceeds the neighbor "
                                  "skin {}; its state would be lost at the next reneighboring. Increase the "
                                  "skin (neighbor command)",
                                  next.gap, atom->tag[i], atom->tag[j], neighbor->skin));
  if (commit) {
    if (was_intact && next.bond_status != thmc::BondStatus::intact)  // broke in this step (rare)
      sums.broken.add(thmc::bond_event<Model>(Slot<Compact>::load(c.slot), next));
    Slot<Compact>::store(c.slot, next);
    *c.touch = 1;
  }
  double **x = atom->x;
  const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
  const bool touching = next.gap < 0.0;  // the step's gap, the same expression as surface_gap
  ++sums.stepped;
  // energy yes: the contact's stored energy (the pair's energy for thermo pe / compute pe/atom,
  // pvector), its dissipation in this step (cumulative in pvector, per atom for a thermal model).
  double stored = 0.0;
  if (energy) {
    stored = Model::stored_energy(pair_coeffs(atom->type[i], atom->type[j]).contact, next, atom->radius[i],
                                  atom->radius[j])
                 .total();
    const double term[energy_terms] = {energy->sliding,  energy->rolling,  energy->twisting,
                                       energy->damping,  energy->breakage, energy->stiffness_change};
    sums.extra[stored_energy] += stored;
    energy_atom[i][0] += 0.5 * stored;
    energy_atom[j][0] += 0.5 * stored;
    for (int k = 0; k < energy_terms; ++k) {
      if (commit) delta_energy[k] += term[k];
      energy_atom[i][1 + k] += 0.5 * term[k];
      energy_atom[j][1 + k] += 0.5 * term[k];
    }
  }
  double **f = atom->f, **torque = atom->torque;
  const thmc::Vec3<double> &F = forces.force_i;
  f[i][0] += F.x; f[i][1] += F.y; f[i][2] += F.z;
  f[j][0] -= F.x; f[j][1] -= F.y; f[j][2] -= F.z;
  torque[i][0] += forces.torque_i.x; torque[i][1] += forces.torque_i.y; torque[i][2] += forces.torque_i.z;
  torque[j][0] += forces.torque_j.x; torque[j][1] += forces.torque_j.y; torque[j][2] += forces.torque_j.z;
  if (evflag) ev_tally_xyz(i, j, atom->nlocal, force->newton_pair, stored, 0.0, F.x, F.y, F.z, -dx, -dy, -dz);
  if (vflag_atom) {
    // The pair virial of ev_tally_xyz, split into the bond force and the rest (the grain part),
    // half to each atom: (x_i - x_j)_a F_b for ab = xx yy zz xy xz yz.
    const thmc::Vec3<double> &B = forces.bond_force_i;
    const thmc::Vec3<double> G = F - B;
    const double d[3] = {-dx, -dy, -dz};
    const double part[2][3] = {{B.x, B.y, B.z}, {G.x, G.y, G.z}};
    for (int p = 0; p < 2; ++p) {
      const double *q = part[p];
      const double w[6] = {0.5 * d[0] * q[0], 0.5 * d[1] * q[1], 0.5 * d[2] * q[2],
                           0.5 * d[0] * q[1], 0.5 * d[0] * q[2], 0.5 * d[1] * q[2]};
      for (int k = 0; k < 6; ++k) {
        split_vatom[i][6 * p + k] += w[k];
        split_vatom[j][6 * p + k] += w[k];
      }
    }
  }

  // Outputs: counts and the bond / grain split of the contact virial (eq. 25).
  const bool bonded = Model::bonded(next);
  sums.extra[intact_bonds] += bonded ? 1.0 : 0.0;
  sums.extra[particle_contacts] += touching ? 1.0 : 0.0;
  sums.extra[total_coordination] += (touching || bonded) ? 1.0 : 0.0;
  if (sums.tally_virial) sums.stress.add(forces, {dx, dy, dz});
}

void PairThmc::fold_counters() {
  constexpr int modes = static_cast<int>(thmc::BreakageCounts::modes);
  double sum[modes];
  MPI_Allreduce(delta_broken, sum, modes, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < modes; ++k) {
    base_broken[k] += sum[k];
    delta_broken[k] = 0.0;
  }
  if (!energy_on) return;
  double energy_sum[energy_terms];
  MPI_Allreduce(delta_energy, energy_sum, energy_terms, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < energy_terms; ++k) {
    base_energy[k] += energy_sum[k];
    delta_energy[k] = 0.0;
  }
}
