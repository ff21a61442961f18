// pair_style thmc: see pair_thmc.h.
#include "pair_thmc.h"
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

namespace {

// Where bond_status lies in a State (gather_contact reads it alone for idle pairs).
const std::ptrdiff_t bond_status_offset = [] {
  const PairThmc::State s{};
  return reinterpret_cast<const char *>(&s.bond_status) - reinterpret_cast<const char *>(&s);
}();

thmc::Vec3<double> vec(const double *a) { return {a[0], a[1], a[2]}; }

// pair_coeff keywords, in restart-file order: the library's keys of the law's parameters
// (thmc/keys.hpp: particle.*, bond.*), so names, units and checks are the library's.
using Coeff = thmc::ParameterKey<thmc::ContactParameters<double>>;

const std::vector<Coeff> &coeffs_table() {
  static const std::vector<Coeff> table =
      thmc::parameter_keys<double>(static_cast<const thmc::ContactParameters<double> *>(nullptr));
  return table;
}

Fix *fix_neigh_history_thmc_creator(LAMMPS *lmp, int narg, char **arg) {
  return new FixNeighHistoryThmc(lmp, narg, arg);
}

const char *const custom_names[3] = {"thmc_temperature", "thmc_pore_pressure", "thmc_salinity"};

// pair_style thmc normalisation: the keyword's values are the library's names (thmc::EnumTable);
// the restart settings store the index in that table (0 published, 1 exact, 2 geometric), fixed by
// the file format.
using Normalisations = thmc::EnumTable<thmc::Normalisation>;
static_assert(Normalisations::values.size() == 3 && Normalisations::values[0].value == thmc::Normalisation::published &&
                  Normalisations::values[1].value == thmc::Normalisation::exact &&
                  Normalisations::values[2].value == thmc::Normalisation::geometric,
              "pair thmc: the restart settings' normalisation index is fixed by the file format");

int normalisation_index(thmc::Normalisation n) {
  int k = 0;
  while (k < 2 && Normalisations::values[k].value != n) ++k;
  return k;
}

}  // namespace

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

void PairThmc::transfer_history(double *source, double *target) {
  State s;
  std::memcpy(&s, source, sizeof(State));
  const State t = swapped(s);
  std::memcpy(target, &t, sizeof(State));
}

// ---- force computation ---------------------------------------------------------------------------

void PairThmc::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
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
  if (energy_on) step_contacts<EnergyModel>(commit, step_dt, step, sums);
  else step_contacts<Model>(commit, step_dt, step, sums);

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

template <class M>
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
  // Every listed pair (i, j) in the list's order, with its history slot and flag.
  const auto for_each_listed = [&](auto &&f) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++)
        f(i, jlist[jj] & NEIGHMASK, &firstvalue[i][state_doubles * jj], &firsttouch[i][jj]);
    }
  };
  if (!batch_kernel) {
    for_each_listed([&](int i, int j, double *slot, int *touch) {
      ContactInput c;
      if (!gather_contact(i, j, slot, touch, commit, c)) return;
      const typename M::StepResult r = M::step(pair_coeffs(type[i], type[j]).contact, c.old, c.kin, step_dt, step);
      scatter_contact(c, r.state, r.forces, commit, sums, energy_of(r.forces));
    });
    return;
  }
  // The same pairs in the same order, W at a time: pending[k] is the k-th queued pair of the batch.
  using Pairs = BatcherOf<M>;
  ContactInput pending[Pairs::width];
  const thmc::ContactParameters<double> *queued_params = nullptr;
  Pairs batcher({atom->x[0], atom->v[0], atom->omega[0], atom->radius}, step_dt, step);
  const auto sink = [&](const typename Pairs::Contact &b, const State &next, const typename M::Forces &forces, bool) {
    scatter_contact(pending[b.tag], next, forces, commit, sums, energy_of(forces));
  };
  for_each_listed([&](int i, int j, double *slot, int *touch) {
    const thmc::ContactParameters<double> &params = pair_coeffs(type[i], type[j]).contact;
    if (batcher.pending() > 0 && &params != queued_params) batcher.flush(sink);  // one type pair per batch
    queued_params = &params;
    const std::size_t k = batcher.pending();
    if (!gather_contact(i, j, slot, touch, commit, pending[k])) return;
    batcher.add(params, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), pending[k].old, k, sink);
  });
  batcher.flush(sink);
}

bool PairThmc::gather_contact(int i, int j, double *slot, int *touch, bool commit, ContactInput &c) {
  double **x = atom->x;
  double *radius = atom->radius;
  // The library's gap: "touching" agrees with the law's to the bit.
  const double gap = thmc::surface_gap(vec(x[i]), vec(x[j]), radius[i], radius[j]);
  c.touching = gap < 0.0;
  if (!c.touching) {
    // Listed but idle (inside the cutoff and skin, apart, unbonded): no force, and nothing to
    // remember (the library resets the particle history too). A pair whose flag is 0 has an
    // all-zero slot (fix neigh/history fills it so, this loop clears it so, bonds form with flag
    // 1): idle without touching the slot. Otherwise only the bond status is read.
    if (*touch == 0) return false;
    thmc::BondStatus status;
    std::memcpy(&status, reinterpret_cast<const char *>(slot) + bond_status_offset, sizeof status);
    if (status == thmc::BondStatus::none) {
      if (commit) {
        *touch = 0;
        static const State none{};
        std::memcpy(slot, &none, sizeof(State));
      }
      return false;
    }
  }
  std::memcpy(&c.old, slot, sizeof(State));
  if (c.old.bond_status == thmc::BondStatus::intact && gap > neighbor->skin)
    error->one(FLERR, fmt::format("pair thmc: the gap {} of an intact bond (atoms {} {}) exceeds the neighbor "
                                  "skin {}; its state would be lost at the next reneighboring. Increase the "
                                  "skin (neighbor command)",
                                  gap, atom->tag[i], atom->tag[j], neighbor->skin));
  double **v = atom->v, **omega = atom->omega;
  c.i = i;
  c.j = j;
  c.slot = slot;
  c.touch = touch;
  c.kin = {vec(x[i]), vec(x[j]), vec(v[i]), vec(v[j]), vec(omega[i]), vec(omega[j]), radius[i], radius[j]};
  c.dx = x[j][0] - x[i][0];
  c.dy = x[j][1] - x[i][1];
  c.dz = x[j][2] - x[i][2];
  return true;
}

void PairThmc::scatter_contact(const ContactInput &c, const State &next, const thmc::ContactForces<double> &forces,
                               bool commit, StepSums &sums, const thmc::EnergyIncrements<double> *energy) {
  const int i = c.i, j = c.j;
  if (commit) {
    std::memcpy(c.slot, &next, sizeof(State));
    *c.touch = 1;
    sums.broken.add(thmc::bond_event<Model>(c.old, next));
  }
  // energy yes: the contact's stored energy (the pair's energy for thermo pe / compute pe/atom,
  // pvector), its dissipation in this step (cumulative in pvector, per atom for a thermal model).
  double stored = 0.0;
  if (energy) {
    stored = Model::stored_energy(pair_coeffs(atom->type[i], atom->type[j]).contact, next, c.kin.radius_i,
                                  c.kin.radius_j)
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
  if (evflag) ev_tally_xyz(i, j, atom->nlocal, force->newton_pair, stored, 0.0, F.x, F.y, F.z, -c.dx, -c.dy, -c.dz);
  if (vflag_atom) {
    // The pair virial of ev_tally_xyz, split into the bond force and the rest (the grain part),
    // half to each atom: (x_i - x_j)_a F_b for ab = xx yy zz xy xz yz.
    const thmc::Vec3<double> &B = forces.bond_force_i;
    const thmc::Vec3<double> G = F - B;
    const double d[3] = {-c.dx, -c.dy, -c.dz};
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
  sums.extra[particle_contacts] += c.touching ? 1.0 : 0.0;
  sums.extra[total_coordination] += (c.touching || bonded) ? 1.0 : 0.0;
  sums.stress.add(forces, {c.dx, c.dy, c.dz});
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

// ---- environment and bonds -----------------------------------------------------------------------

thmc::Environment<double> PairThmc::global_environment() {
  double value[3];
  for (int k = 0; k < 3; ++k) {
    const std::string &s = environment_text[k];
    if (s.compare(0, 2, "v_") == 0) {
      const int ivar = input->variable->find(s.c_str() + 2);
      if (ivar < 0) error->all(FLERR, "pair thmc: environment variable " + s.substr(2) + " does not exist");
      if (!input->variable->equalstyle(ivar))
        error->all(FLERR, "pair thmc: environment variable " + s.substr(2) + " is not equal-style");
      value[k] = input->variable->compute_equal(ivar);
    } else {
      value[k] = utils::numeric(FLERR, s.c_str(), false, lmp);
    }
  }
  return {value[0], value[1], value[2]};
}

thmc::Environment<double> PairThmc::pair_environment(int i, int j, const thmc::Environment<double> &global) {
  if (!environment_per_atom) return global;
  double value[3];
  for (int k = 0; k < 3; ++k) {
    const double *d = atom->dvector[custom_index[k]];
    value[k] = 0.5 * (d[i] + d[j]);  // the bond sits between the two grains
  }
  return {value[0], value[1], value[2]};
}

thmc::HydrateProperties<double> PairThmc::hydrate(const thmc::Environment<double> &env, double bond_volume) {
  try {
    thmc::HydrateOptions<double> options{};
    options.normalisation = normalisation;
    options.size_effect = size_effect;
    const thmc::HydrateProperties<double> h = thmc::hydrate_properties(env, options, bond_volume);
    caveats_met |= thmc::domain::caveats(env);
    return h;
  } catch (const std::exception &e) {
    error->one(FLERR, std::string("pair thmc: ") + e.what());
  }
  return {};
}

void PairThmc::report_caveats() {
  const unsigned local = caveats_met.bits();
  unsigned all = 0;
  MPI_Allreduce(&local, &all, 1, MPI_UNSIGNED, MPI_BOR, world);
  caveats_met = thmc::Caveats{};
  caveat_log.first_seen(thmc::Caveats::from_bits(all)).for_each([&](thmc::Caveat c) {
    if (comm->me == 0)
      error->warning(FLERR, fmt::format("pair thmc: {}: {}", thmc::to_string(c), thmc::domain::explain(c)));
  });
}

long long PairThmc::form_bonds(int groupbit) {
  fix_history->changed();
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type, *mask = atom->mask;
  if (environment_per_atom) thmc_compat::forward_comm(comm, this);
  const thmc::Environment<double> global = global_environment();
  // Per bond: its own environment (environment/atom) or its own volume (size_effect weibull).
  const bool weibull = size_effect.kind == thmc::SizeEffectKind::weibull;
  const thmc::HydrateProperties<double> global_hydrate =
      environment_per_atom || weibull ? thmc::HydrateProperties<double>{} : hydrate(global);
  double formed = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      double *slot = &fix_history->firstvalue[i][state_doubles * jj];
      State s;
      std::memcpy(&s, slot, sizeof(State));
      if (s.bond_status != thmc::BondStatus::none) continue;  // intact stays, broken does not re-form
      const double gap = thmc::surface_gap(vec(x[i]), vec(x[j]), radius[i], radius[j]);
      const TypePair &c = pair_coeffs(type[i], type[j]);
      try {
        if (!thmc::forms_bond(radius[i], radius[j], gap, c.contact.bond.radius_multiplier, c.contact.bond.critical_slenderness))
          continue;
        const thmc::HydrateProperties<double> h =
            environment_per_atom || weibull
                ? hydrate(pair_environment(i, j, global),
                          weibull ? thmc::size_effect_volume(radius[i], radius[j], gap, c.contact.bond.radius_multiplier)
                                  : 0.0)
                : global_hydrate;
        if (!thmc::form_bond<Model>(s, radius[i], radius[j], gap, c.contact.bond, h)) continue;
      } catch (const std::exception &e) {
        error->one(FLERR, std::string("pair thmc: bond formation: ") + e.what());
      }
      std::memcpy(slot, &s, sizeof(State));
      fix_history->firstflag[i][jj] = 1;
      formed += 1.0;
    }
  }
  double total = 0.0;
  MPI_Allreduce(&formed, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  report_caveats();
  if (comm->me == 0)
    utils::logmesg(lmp, fmt::format("pair thmc: {} bonds formed at step {}\n", static_cast<long long>(total),
                                    update->ntimestep));
  return static_cast<long long>(total);
}

std::vector<thmc::ParticlePair<double>> PairThmc::formation_candidates(int groupbit) {
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type, *mask = atom->mask;
  std::vector<thmc::ParticlePair<double>> pairs;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      const double gap = thmc::surface_gap(vec(x[i]), vec(x[j]), radius[i], radius[j]);
      const double m_cri = pair_coeffs(type[i], type[j]).contact.bond.critical_slenderness;
      if (thmc::forms_bond(radius[i], radius[j], gap, 1.0, m_cri)) pairs.push_back({radius[i], radius[j], gap});
    }
  }
  return pairs;
}

double PairThmc::critical_slenderness() {
  double m_cri = -1.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) continue;
      const double m = pair_coeffs(i, j).contact.bond.critical_slenderness;
      if (m_cri >= 0.0 && m != m_cri)
        error->all(FLERR, "pair thmc: a saturation target needs one critical_slenderness for every type pair");
      m_cri = m;
    }
  if (m_cri < 0.0) error->all(FLERR, "pair thmc: no pair_coeff set");
  return m_cri;
}

void PairThmc::set_radius_multiplier(double lambda) {
  for (TypePair &c : coeffs) c.contact.bond.radius_multiplier = lambda;
  for (TypePair &c : coeffs) {
    try {
      thmc::validate(c.contact.bond);
    } catch (const std::exception &e) {
      error->all(FLERR, std::string("pair thmc: radius multiplier: ") + e.what());
    }
  }
}

void PairThmc::update_bonds() {
  if (environment_per_atom) thmc_compat::forward_comm(comm, this);
  const thmc::Environment<double> global = global_environment();
  const thmc::HydrateProperties<double> global_hydrate = environment_per_atom ? thmc::HydrateProperties<double>{}
                                                                               : hydrate(global);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      double *slot = &fix_history->firstvalue[i][state_doubles * jj];
      State s;
      std::memcpy(&s, slot, sizeof(State));
      if (s.bond_status != thmc::BondStatus::intact) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      s = Model::update_environment(s, environment_per_atom ? hydrate(pair_environment(i, j, global))
                                                            : global_hydrate);
      std::memcpy(slot, &s, sizeof(State));
    }
  }
  report_caveats();
}

// Ghost copies of the per-atom environment are refreshed before they are used, so that a bond
// across a rank boundary sees the values of this step, as it would on one rank.
int PairThmc::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/) {
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; ++k) buf[m++] = atom->dvector[custom_index[k]][list[i]];
  return m;
}

void PairThmc::unpack_forward_comm(int n, int first, double *buf) {
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 3; ++k) atom->dvector[custom_index[k]][i] = buf[m++];
}


// ---- settings and coefficients -------------------------------------------------------------------

void PairThmc::settings(int narg, char **arg) {
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "environment") == 0) {
      if (iarg + 4 > narg) error->all(FLERR, "pair_style thmc: environment needs T (K) P (Pa) w (wt% NaCl)");
      environment_per_atom = false;
      for (int k = 0; k < 3; ++k) {
        environment_text[k] = arg[iarg + 1 + k];
        if (environment_text[k].compare(0, 2, "v_") != 0) {  // a number: checked now, against the model's domain
          const double v = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
          const std::string why = k == 0 ? thmc::domain::temperature_problem(v)
                                  : k == 1 ? thmc::domain::pressure_problem(v) : std::string();
          if (!why.empty())
            error->all(FLERR, fmt::format("pair_style thmc environment: {} = {} {}: {}", k == 0 ? "T" : "P",
                                          arg[iarg + 1 + k], k == 0 ? "K" : "Pa", why));
        }
      }
      iarg += 4;
    } else if (strcmp(arg[iarg], "environment/atom") == 0) {
      environment_per_atom = true;
      iarg += 1;
    } else if (strcmp(arg[iarg], "update") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style thmc: update needs N (steps, 0 = never)");
      update_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (update_every < 0) error->all(FLERR, "pair_style thmc: update N must be >= 0");
      iarg += 2;
    } else if (strcmp(arg[iarg], "kernel") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style thmc: kernel needs batch or scalar");
      if (strcmp(arg[iarg + 1], "batch") == 0) batch_kernel = true;
      else if (strcmp(arg[iarg + 1], "scalar") == 0) batch_kernel = false;
      else error->all(FLERR, std::string("pair_style thmc: kernel ") + arg[iarg + 1] + ": expected batch or scalar");
      iarg += 2;
    } else if (strcmp(arg[iarg], "normalisation") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "pair_style thmc: normalisation needs " + thmc::enum_names<thmc::Normalisation>());
      if (!thmc::parse_enum(arg[iarg + 1], normalisation))
        error->all(FLERR, std::string("pair_style thmc: normalisation ") + arg[iarg + 1] + ": expected " +
                              thmc::enum_names<thmc::Normalisation>());
      iarg += 2;
    } else if (strcmp(arg[iarg], "size_effect") == 0) {
      const std::string usage = "pair_style thmc: size_effect needs constant alpha_s or weibull m";
      if (iarg + 3 > narg) error->all(FLERR, usage);
      thmc::SizeEffectKind kind{};
      if (!thmc::parse_enum(arg[iarg + 1], kind))
        error->all(FLERR, std::string("pair_style thmc: size_effect ") + arg[iarg + 1] + ": expected " +
                              thmc::enum_names<thmc::SizeEffectKind>());
      const double value = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      try {
        size_effect = kind == thmc::SizeEffectKind::constant ? thmc::constant_size_effect(value)
                                                             : thmc::weibull_size_effect(value);
      } catch (const std::exception &e) {
        error->all(FLERR, std::string("pair_style thmc size_effect: ") + e.what());
      }
      iarg += 3;
    } else if (strcmp(arg[iarg], "energy") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style thmc: energy needs yes or no");
      if (strcmp(arg[iarg + 1], "yes") == 0) energy_on = true;
      else if (strcmp(arg[iarg + 1], "no") == 0) energy_on = false;
      else error->all(FLERR, std::string("pair_style thmc: energy ") + arg[iarg + 1] + ": expected yes or no");
      iarg += 2;
    } else {
      error->all(FLERR, std::string("pair_style thmc: unknown keyword ") + arg[iarg]);
    }
  }
}

void PairThmc::coeff(int narg, char **arg) {
  if (narg < 2 || narg % 2 != 0)
    error->all(FLERR, "pair_coeff thmc: I J followed by keyword value pairs");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  TypePair c{};  // library defaults (paper Table 3)
  // keyword value: read and checked by the library (thmc::set_parameter: the name, the number,
  // the table's range and the physical range; an unknown name gets the closest known one)
  try {
    for (int iarg = 2; iarg < narg; iarg += 2) thmc::set_parameter(c.contact, arg[iarg], arg[iarg + 1]);
    thmc::validate(c.contact);
  } catch (const std::exception &e) {
    error->all(FLERR, std::string("pair_coeff thmc: ") + e.what());
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      pair_coeffs(i, j) = c;
      pair_coeffs(j, i) = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "pair_coeff thmc: no type pair selected");
}

void PairThmc::init_style() {
  // The law's parameters, positions, forces and the environment are SI (m, kg, s, N, Pa, K): in
  // another unit style every number would be read at the wrong scale.
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, fmt::format("pair thmc needs units si (the thmc law is in SI: m, kg, s, N, Pa, K); this "
                                  "input has units {}",
                                  update->unit_style));
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair thmc requires atom attributes radius, omega, torque (atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair thmc requires ghost atoms store velocity (comm_modify vel yes)");
  if (!force->newton_pair)
    error->all(FLERR, "pair thmc requires newton pair on: each contact is then computed once, on one rank, "
                      "so no bond has two copies of its state");
  if (size_effect.kind == thmc::SizeEffectKind::weibull && update_every > 0)
    error->all(FLERR, "pair thmc: size_effect weibull needs update 0: a bond's alpha_s comes from its volume at "
                      "formation, which the contact state does not keep, so it cannot follow the environment");
  if (environment_per_atom)
    for (int k = 0; k < 3; ++k) {
      int flag = 0, cols = 0;
      custom_index[k] = atom->find_custom(custom_names[k], flag, cols);
      if (custom_index[k] < 0 || flag != 1 || cols != 0)
        error->all(FLERR, fmt::format("pair thmc environment/atom needs the per-atom double d_{} "
                                      "(fix property/atom d_{} ghost yes)",
                                      custom_names[k], custom_names[k]));
    }
  else
    global_environment();  // checks numbers and variables now

  thmc_compat::request_size_history_list(neighbor, this, instance_me);
  dt = update->dt;

  if (fix_history == nullptr) {
    const std::string cmd =
        fmt::format("NEIGH_HISTORY_THMC{} all NEIGH_HISTORY/THMC {}", instance_me, static_cast<int>(state_doubles));
    fix_history = static_cast<FixNeighHistoryThmc *>(
        modify->replace_fix("NEIGH_HISTORY_THMC_DUMMY" + std::to_string(instance_me), cmd, 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
  Fix *history = thmc_compat::fix_by_id(modify, "NEIGH_HISTORY_THMC" + std::to_string(instance_me));
  if (history == nullptr) error->all(FLERR, "pair thmc: its fix neigh/history is missing");
  fix_history = dynamic_cast<FixNeighHistoryThmc *>(history);
  if (fix_history == nullptr) error->all(FLERR, "pair thmc: its history fix has the wrong style");

  // Largest radius per type (for the cutoff).
  std::vector<double> onerad(maxrad.size(), 0.0);
  for (int i = 0; i < atom->nlocal; i++) onerad[atom->type[i]] = MAX(onerad[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(onerad.data() + 1, maxrad.data() + 1, atom->ntypes, MPI_DOUBLE, MPI_MAX, world);

  fold_counters();
}

double PairThmc::init_one(int i, int j) {
  if (setflag[i][j] == 0) error->all(FLERR, fmt::format("pair thmc: no pair_coeff for types {} {}", i, j));
  pair_coeffs(j, i) = pair_coeffs(i, j);
  // Contact reach plus twice the largest gap at which a bond can form (g <= m_cri w_MH), so that
  // compute pair/local sees bonded pairs across their gaps.
  const thmc::BondParameters<double> &b = pair_coeffs(i, j).contact.bond;
  const double lambda = MAX(b.radius_multiplier, formation_reach);
  const double bond_gap = b.critical_slenderness * 2.0 * lambda * MIN(maxrad[i], maxrad[j]);
  return maxrad[i] + maxrad[j] + 2.0 * bond_gap;
}

// Reach of a pair of radii (neighbor style multi): contact plus twice the largest bond gap.
double PairThmc::radii2cut(double r1, double r2) {
  double width_factor = 0.0;  // largest 2 lambda m_cri over the type pairs: bond gap <= factor min(r1, r2)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (allocated && setflag[i][j])
        width_factor = MAX(width_factor, 2.0 * MAX(pair_coeffs(i, j).contact.bond.radius_multiplier, formation_reach) *
                                             pair_coeffs(i, j).contact.bond.critical_slenderness);
  return r1 + r2 + 2.0 * width_factor * MIN(r1, r2);
}
double PairThmc::atom2cut(int i) { return radii2cut(atom->radius[i], atom->radius[i]); }

void PairThmc::reset_dt() { dt = update->dt; }

// The per-contact states live in fix neigh/history (its memory_usage); here the per-atom split.
double PairThmc::memory_usage() {
  return Pair::memory_usage() + static_cast<double>(split_vatom_rows) * split_columns * sizeof(double) +
         static_cast<double>(energy_atom_rows) * energy_columns * sizeof(double);
}

// ---- restart: settings, coefficients and the broken-bond counters ---------------------------------
// (every bond's State travels with fix neigh/history's per-atom restart data)
//
// The settings record opens with a layout record, so that a restart file written by a build with
// another contact state is refused instead of misread:
//   char[8] "THMCPAIR", int record format, int thmc version (major * 10000 + minor * 100 + patch),
//   int feature bits (thmc::feature), int doubles of State per contact, uint64 State layout
//   (thmc::state_layout_fingerprint, the library's, as the reference DEM's checkpoints), int
//   pair_coeff parameters per type pair, uint64 FNV-1a 64 of their names.
// The settings follow (record format 5): int environment/atom, the three environment texts (int
// length, chars), int update N, int normalisation (0 published, 1 exact, 2 geometric), double[8]
// broken-bond counters, int energy (0 no, 1 yes), double[6] cumulative dissipation (the
// EnergyIncrements terms), the size effect field by field as thmc::SizeEffect describes it (an
// enum as an int, a real as a double: int kind, double alpha, m, v_ref). Format 4 (before the size_effect keyword) is read with the paper's constant alpha_s;
// format 3 (before the energy budget) also with energy no and zero dissipation; formats 1 and 2 (before the library's fingerprint and the bond part's own
// parameters) are refused with their format and thmc version named.

namespace {

constexpr char layout_tag[8] = {'T', 'H', 'M', 'C', 'P', 'A', 'I', 'R'};
constexpr int layout_format = 5;
constexpr int oldest_readable_format = 3;  // read without the energy fields
constexpr int library_version = THMC_VERSION_MAJOR * 10000 + THMC_VERSION_MINOR * 100 + THMC_VERSION_PATCH;
constexpr int broken_counters = 8;  // double[8] in the settings record
static_assert(thmc::BreakageCounts::modes == broken_counters, "pair thmc: the restart settings hold 8 counters");

std::uint64_t state_layout() { return thmc::state_layout_fingerprint<PairThmc::State>(); }

int feature_bits() {
  using M = PairThmc::Model;
  return (M::has_rolling ? int(thmc::feature::rolling) : 0) | (M::has_twisting ? int(thmc::feature::twisting) : 0) |
         (M::has_bond ? int(thmc::feature::bond) : 0) |
         (M::has_environment_updates ? int(thmc::feature::environment_updates) : 0);
}

std::string feature_text(int bits) {
  std::string t;
  const char *names[4] = {"rolling", "twisting", "bond", "environment_updates"};
  for (int k = 0; k < 4; ++k)
    if (bits & (1 << k)) t += (t.empty() ? "" : "|") + std::string(names[k]);
  if (bits >> 4) t += (t.empty() ? "" : "|") + fmt::format("unknown bits {:#x}", bits >> 4);
  return t.empty() ? "none" : t;
}

std::string version_text(int v) { return fmt::format("{}.{}.{}", v / 10000, v / 100 % 100, v % 100); }

std::uint64_t coeff_names() {
  thmc::Fnv1a64 h;
  for (const Coeff &c : coeffs_table()) h.add(c.name.c_str());
  return h.value;
}

struct LayoutRecord {
  char tag[8];
  int format, version, features, state_doubles;
  std::uint64_t state_layout;
  int coeffs;
  std::uint64_t coeff_names;
};

}  // namespace

void PairThmc::write_restart_settings(FILE *fp) {
  fwrite(layout_tag, 1, sizeof layout_tag, fp);
  const int head[4] = {layout_format, library_version, feature_bits(), state_doubles};
  fwrite(head, sizeof(int), 4, fp);
  const std::uint64_t layout = state_layout();
  fwrite(&layout, sizeof layout, 1, fp);
  const int coeffs = static_cast<int>(coeffs_table().size());
  fwrite(&coeffs, sizeof(int), 1, fp);
  const std::uint64_t names = coeff_names();
  fwrite(&names, sizeof names, 1, fp);

  const int per_atom = environment_per_atom ? 1 : 0;
  fwrite(&per_atom, sizeof(int), 1, fp);
  for (const std::string &s : environment_text) {
    const int n = static_cast<int>(s.size());
    fwrite(&n, sizeof(int), 1, fp);
    fwrite(s.data(), 1, static_cast<size_t>(n), fp);
  }
  fwrite(&update_every, sizeof(int), 1, fp);
  const int reading = normalisation_index(normalisation);
  fwrite(&reading, sizeof(int), 1, fp);
  fwrite(base_broken, sizeof(double), broken_counters, fp);
  const int energy = energy_on ? 1 : 0;
  fwrite(&energy, sizeof(int), 1, fp);
  fwrite(base_energy, sizeof(double), energy_terms, fp);
  thmc::for_each_field(size_effect, [fp](const thmc::FieldInfo &, const auto &v) {
    if constexpr (std::is_enum_v<std::decay_t<decltype(v)>>) {
      const int code = static_cast<int>(v);
      fwrite(&code, sizeof(int), 1, fp);
    } else {
      const double x = v;
      fwrite(&x, sizeof(double), 1, fp);
    }
  });
}

// Refuses (on every rank) a layout record that this build cannot continue, naming what differs.
static void check_layout(Error *error, const LayoutRecord &r, const std::string &file) {
  const std::string where = "pair thmc: restart file '" + file + "': ";
  if (std::memcmp(r.tag, layout_tag, sizeof layout_tag) != 0)
    error->all(FLERR, where + "no pair thmc layout record (written by an older pair thmc, or damaged): it cannot "
                              "be continued by this build");
  if (r.format < oldest_readable_format)
    error->all(FLERR, where + fmt::format("settings of format {}, written by thmc {} before the contact-state "
                                          "fingerprint of the library and the bond part's own parameters (format "
                                          "{}): this build cannot continue it; finish that run with the build "
                                          "that wrote it, or start again from a data file",
                                          r.format, version_text(r.version), oldest_readable_format));
  if (r.format > layout_format)
    error->all(FLERR, where + fmt::format("layout record of format {}, this build reads {}", r.format, layout_format));
  const std::string writer = fmt::format("thmc {}, features {}, {} doubles of contact state", version_text(r.version),
                                         feature_text(r.features), r.state_doubles);
  const std::string reader = fmt::format("thmc {}, features {}, {} doubles", version_text(library_version),
                                         feature_text(feature_bits()), static_cast<int>(PairThmc::state_doubles));
  if (r.features != feature_bits() || r.state_doubles != PairThmc::state_doubles)
    error->all(FLERR, where + fmt::format("written with {}; this build has {}: its per-contact states cannot be read",
                                          writer, reader));
  if (r.state_layout != state_layout())
    error->all(FLERR, where + fmt::format("contact-state layout {:#x} ({}) differs from this build's {:#x} ({}): "
                                          "fields added, renamed or moved",
                                          r.state_layout, writer, state_layout(), reader));
  if (r.coeffs != static_cast<int>(coeffs_table().size()) || r.coeff_names != coeff_names())
    error->all(FLERR, where + fmt::format("{} pair_coeff parameters per type pair (names {:#x}, thmc {}), this "
                                          "build {} (names {:#x}, thmc {})",
                                          r.coeffs, r.coeff_names, version_text(r.version), coeffs_table().size(),
                                  coeff_names(), version_text(library_version)));
}

void PairThmc::read_restart_settings(FILE *fp) {
  LayoutRecord record{};
  int per_atom = 0;
  int length[3] = {};
  char text[3][256] = {};
  int bad_length = 0;
  int reading = 0;
  int energy = 0;
  thmc::SizeEffect<double> effect{};  // the paper's constant: what files before format 5 had
  int effect_code[2] = {0, 0};  // {a code out of range was read, that code}
  if (comm->me == 0) {
    utils::sfread(FLERR, record.tag, 1, sizeof record.tag, fp, nullptr, error);
    if (std::memcmp(record.tag, layout_tag, sizeof layout_tag) == 0) {
      int head[4];
      utils::sfread(FLERR, head, sizeof(int), 4, fp, nullptr, error);
      record.format = head[0], record.version = head[1], record.features = head[2], record.state_doubles = head[3];
      utils::sfread(FLERR, &record.state_layout, sizeof record.state_layout, 1, fp, nullptr, error);
      utils::sfread(FLERR, &record.coeffs, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &record.coeff_names, sizeof record.coeff_names, 1, fp, nullptr, error);
    }
  }
  MPI_Bcast(&record, static_cast<int>(sizeof record), MPI_BYTE, 0, world);
  // Called by the read_restart command only, whose first argument is the file.
  restart_file = input->narg > 0 ? input->arg[0] : "(unnamed)";
  check_layout(error, record, restart_file);
  if (comm->me == 0) {
    utils::sfread(FLERR, &per_atom, sizeof(int), 1, fp, nullptr, error);
    for (int k = 0; k < 3 && !bad_length; ++k) {
      utils::sfread(FLERR, &length[k], sizeof(int), 1, fp, nullptr, error);
      if (length[k] < 0 || length[k] > 255) {
        bad_length = length[k] < 0 ? -1 : length[k];
        break;
      }
      utils::sfread(FLERR, text[k], 1, static_cast<size_t>(length[k]), fp, nullptr, error);
    }
    if (!bad_length) {
      utils::sfread(FLERR, &update_every, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &reading, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, base_broken, sizeof(double), broken_counters, fp, nullptr, error);
      if (record.format >= 4) {
        utils::sfread(FLERR, &energy, sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, base_energy, sizeof(double), energy_terms, fp, nullptr, error);
      } else {
        energy = 0;
        for (double &d : base_energy) d = 0.0;
      }
      if (record.format >= 5) {
        thmc::for_each_field(effect, [&](const thmc::FieldInfo &f, auto &v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_enum_v<V>) {
            int code = 0;
            utils::sfread(FLERR, &code, sizeof(int), 1, fp, nullptr, error);
            if (code < 0 || code >= f.codes) effect_code[0] = 1, effect_code[1] = code;
            else v = static_cast<V>(code);
          } else {
            utils::sfread(FLERR, &v, sizeof(double), 1, fp, nullptr, error);
          }
        });
      }
    }
  }
  MPI_Bcast(&bad_length, 1, MPI_INT, 0, world);
  if (bad_length)
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: an environment text of length {} (0 to 255)",
                                  restart_file, bad_length));
  MPI_Bcast(&per_atom, 1, MPI_INT, 0, world);
  MPI_Bcast(length, 3, MPI_INT, 0, world);
  MPI_Bcast(&text[0][0], 3 * 256, MPI_CHAR, 0, world);
  MPI_Bcast(&update_every, 1, MPI_INT, 0, world);
  MPI_Bcast(&reading, 1, MPI_INT, 0, world);
  MPI_Bcast(base_broken, broken_counters, MPI_DOUBLE, 0, world);
  MPI_Bcast(&energy, 1, MPI_INT, 0, world);
  MPI_Bcast(base_energy, energy_terms, MPI_DOUBLE, 0, world);
  MPI_Bcast(&effect, static_cast<int>(sizeof effect), MPI_BYTE, 0, world);  // plain data, one layout
  MPI_Bcast(effect_code, 2, MPI_INT, 0, world);
  if (effect_code[0])
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: size effect kind {} (must be {})",
                                  restart_file, effect_code[1], thmc::enum_names<thmc::SizeEffectKind>()));
  size_effect = effect;
  try {
    thmc::validate(size_effect);
  } catch (const std::exception &e) {
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: {}", restart_file, e.what()));
  }
  if (energy != 0 && energy != 1)
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: energy {} (0 no, 1 yes)", restart_file, energy));
  energy_on = energy != 0;
  if (reading < 0 || reading > 2)
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: normalisation {} (0 published, 1 exact, "
                                  "2 geometric)",
                                  restart_file, reading));
  normalisation = Normalisations::values[reading].value;
  environment_per_atom = per_atom != 0;
  for (int k = 0; k < 3; ++k) environment_text[k].assign(text[k], static_cast<size_t>(length[k]));
  for (double &d : delta_broken) d = 0.0;
  for (double &d : delta_energy) d = 0.0;
}

void PairThmc::write_restart(FILE *fp) {
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j])
        for (const Coeff &k : coeffs_table()) fwrite(&k.field(pair_coeffs(i, j).contact), sizeof(double), 1, fp);
    }
}

void PairThmc::read_restart(FILE *fp) {
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        const std::vector<Coeff> &table = coeffs_table();
        std::vector<double> value(table.size());
        if (me == 0) utils::sfread(FLERR, value.data(), sizeof(double), value.size(), fp, nullptr, error);
        MPI_Bcast(value.data(), static_cast<int>(value.size()), MPI_DOUBLE, 0, world);
        for (std::size_t k = 0; k < table.size(); ++k) {
          table[k].field(pair_coeffs(i, j).contact) = value[k];
          table[k].field(pair_coeffs(j, i).contact) = value[k];
        }
      }
    }
}

// ---- per-contact output (compute pair/local): pure, reads the stored state ------------------------

int PairThmc::find_history(int i, int j, State &state) {
  state = State{};
  const int nlocal = atom->nlocal;
  if (i < nlocal) {
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
      if ((jlist[jj] & NEIGHMASK) == j) {
        std::memcpy(&state, &fix_history->firstvalue[i][state_doubles * jj], sizeof(State));
        return 1;
      }
  }
  if (j < nlocal) {
    const int *ilist = list->firstneigh[j];
    for (int jj = 0; jj < list->numneigh[j]; jj++)
      if ((ilist[jj] & NEIGHMASK) == i) {
        State s;
        std::memcpy(&s, &fix_history->firstvalue[j][state_doubles * jj], sizeof(State));
        state = swapped(s);
        return 1;
      }
  }
  return 0;
}

double PairThmc::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                        double /*factor_lj*/, double &fforce) {
  State s;
  find_history(i, j, s);
  const double r = std::sqrt(rsq);
  const double gap = r - atom->radius[i] - atom->radius[j];
  const bool broken = s.bond_status == thmc::BondStatus::broken;
  const bool intact = s.bond_status == thmc::BondStatus::intact;
  const double shear2 = thmc::dot(s.bond_shear_force, s.bond_shear_force);
  const double rolling2 = thmc::dot(s.bond_rolling_moment, s.bond_rolling_moment);
  const double twisting2 = s.bond_twisting_moment * s.bond_twisting_moment;
  svector[0] = static_cast<double>(s.bond_status);  // 0 none, 1 intact, 2 broken
  svector[1] = broken ? static_cast<double>(s.failure_side) : -1.0;  // 0 tension, 1 compression
  svector[2] = broken ? static_cast<double>(s.failure_term) : -1.0;  // 0 normal, 1 shear, 2 rolling, 3 twisting
  svector[3] = broken ? static_cast<double>(s.breakage_step) : -1.0;
  svector[4] = intact ? s.bond_normal_force : 0.0;
  svector[5] = std::sqrt(shear2);
  svector[6] = std::sqrt(rolling2);
  svector[7] = std::fabs(s.bond_twisting_moment);
  svector[8] = intact ? thmc::unchecked::envelope_check_squared(
                            s.bond_normal_force, shear2, rolling2, twisting2,
                            thmc::BondResistances<double>{s.bond.tensile_resistance, s.bond.compressive_resistance,
                                                          s.bond.bond_radius})
                            .utilisation
                      : 0.0;
  // Particle normal force from the current overlap (Table 2), plus the bond's.
  const thmc::ParticleStiffness<double> k =
      thmc::particle_stiffness(pair_coeffs(itype, jtype).contact.particle, atom->radius[i], atom->radius[j]);
  const double particle_normal = gap < 0.0 ? k.normal * (-gap) : 0.0;
  svector[9] = particle_normal;
  fforce = (particle_normal + svector[4]) / r;
  return 0.0;
}
