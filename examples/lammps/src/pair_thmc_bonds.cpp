// pair thmc: the environment, bond formation and updates, and the per-contact output (single).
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
  for_each_listed_slot(list, fix_history, slot_doubles(), [&](int i, int j, double *slot, int *flag) {
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) return;
    State s = load_state(slot);
    if (s.bond_status != thmc::BondStatus::none) return;  // intact stays, broken does not re-form
    const double gap = thmc::surface_gap(vec(x[i]), vec(x[j]), radius[i], radius[j]);
    const TypePair &c = pair_coeffs(type[i], type[j]);
    try {
      if (!thmc::forms_bond(radius[i], radius[j], gap, c.contact.bond.radius_multiplier, c.contact.bond.critical_slenderness))
        return;
      const thmc::HydrateProperties<double> h =
          environment_per_atom || weibull
              ? hydrate(pair_environment(i, j, global),
                        weibull ? thmc::size_effect_volume(radius[i], radius[j], gap, c.contact.bond.radius_multiplier)
                                : 0.0)
              : global_hydrate;
      if (!thmc::form_bond<Model>(s, radius[i], radius[j], gap, c.contact.bond, h)) return;
    } catch (const std::exception &e) {
      error->one(FLERR, std::string("pair thmc: bond formation: ") + e.what());
    }
    store_state(slot, s);
    *flag = 1;
    formed += 1.0;
  });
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
  for_each_listed_pair(list, [&](int i, int j, int) {
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) return;
    const double gap = thmc::surface_gap(vec(x[i]), vec(x[j]), radius[i], radius[j]);
    const double m_cri = pair_coeffs(type[i], type[j]).contact.bond.critical_slenderness;
    if (thmc::forms_bond(radius[i], radius[j], gap, 1.0, m_cri)) pairs.push_back({radius[i], radius[j], gap});
  });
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
  for_each_listed_slot(list, fix_history, slot_doubles(), [&](int i, int j, double *slot, int *) {
    State s = load_state(slot);
    if (s.bond_status != thmc::BondStatus::intact) return;
    s = Model::update_environment(s, environment_per_atom ? hydrate(pair_environment(i, j, global))
                                                          : global_hydrate);
    store_state(slot, s);
  });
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



// ---- per-contact output (compute pair/local): pure, reads the stored state ------------------------

int PairThmc::find_history(int i, int j, State &state) {
  state = State{};
  const int nlocal = atom->nlocal;
  if (i < nlocal) {
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
      if ((jlist[jj] & NEIGHMASK) == j) {
        state = load_state(&fix_history->firstvalue[i][slot_doubles() * jj]);
        return 1;
      }
  }
  if (j < nlocal) {
    const int *ilist = list->firstneigh[j];
    for (int jj = 0; jj < list->numneigh[j]; jj++)
      if ((ilist[jj] & NEIGHMASK) == i) {
        state = swapped(load_state(&fix_history->firstvalue[j][slot_doubles() * jj]));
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
