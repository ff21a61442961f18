// pair thmc: pair_style keywords, pair_coeff, init and cutoffs.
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

// ---- settings and coefficients -------------------------------------------------------------------

void PairThmc::settings(int narg, char **arg) {
  int iarg = 0;
  // A keyword of two values at arg[iarg]: true for `first`, false for `second`, else an error.
  const auto choice = [&](const char *keyword, const char *first, const char *second) {
    if (iarg + 2 > narg) error->all(FLERR, fmt::format("pair_style thmc: {} needs {} or {}", keyword, first, second));
    if (strcmp(arg[iarg + 1], first) == 0) return true;
    if (strcmp(arg[iarg + 1], second) != 0)
      error->all(FLERR, fmt::format("pair_style thmc: {} {}: expected {} or {}", keyword, arg[iarg + 1], first, second));
    return false;
  };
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
      batch_kernel = choice("kernel", "batch", "scalar");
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
      energy_on = choice("energy", "yes", "no");
      iarg += 2;
    } else if (strcmp(arg[iarg], "storage") == 0) {
      compact_storage = !choice("storage", "double", "float");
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
        fmt::format("NEIGH_HISTORY_THMC{} all NEIGH_HISTORY/THMC {}", instance_me, slot_doubles());
    fix_history = static_cast<FixNeighHistoryThmc *>(
        modify->replace_fix("NEIGH_HISTORY_THMC_DUMMY" + std::to_string(instance_me), cmd, 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
  Fix *history = thmc_compat::fix_by_id(modify, "NEIGH_HISTORY_THMC" + std::to_string(instance_me));
  if (history == nullptr) error->all(FLERR, "pair thmc: its fix neigh/history is missing");
  fix_history = dynamic_cast<FixNeighHistoryThmc *>(history);
  if (fix_history == nullptr) error->all(FLERR, "pair thmc: its history fix has the wrong style");
  if (fix_history->values_per_contact() != slot_doubles())
    error->all(FLERR, fmt::format("pair thmc: storage {} keeps {} doubles of history per contact, this simulation's "
                                  "history has {}: storage cannot change once pair thmc has run (write the states "
                                  "with thmc/states write and read them into a new simulation)",
                                  compact_storage ? "float" : "double", slot_doubles(),
                                  fix_history->values_per_contact()));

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
