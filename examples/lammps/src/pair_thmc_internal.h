// What the sources of pair thmc share (internal to the adapter: pair_thmc*.cpp).
#ifndef LMP_PAIR_THMC_INTERNAL_H
#define LMP_PAIR_THMC_INTERNAL_H

#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include <thmc/keys.hpp>

#include "fix_neigh_history_thmc.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_thmc.h"

namespace LAMMPS_NS {
namespace pair_thmc_detail {

// Where bond_status lies in a State (needs_kernel and scatter_contact read it alone).
inline const std::ptrdiff_t bond_status_offset = [] {
  const PairThmc::State s{};
  return reinterpret_cast<const char *>(&s.bond_status) - reinterpret_cast<const char *>(&s);
}();
// The same in a compact record (storage float).
inline const std::ptrdiff_t compact_status_offset = PairThmc::CompactState::offset("bond_status");

// A State in its history slot: byte for byte (storage double) or packed (storage float).
template <bool Compact>
struct Slot {
  using State = PairThmc::State;
  static State load(const double *slot) {
    if constexpr (Compact) {
      return PairThmc::CompactState::unpack(slot);
    } else {
      State s;
      std::memcpy(&s, slot, sizeof(State));
      return s;
    }
  }
  static void store(double *slot, const State &s) {
    if constexpr (Compact) PairThmc::CompactState::pack(s, slot);
    else std::memcpy(slot, &s, sizeof(State));
  }
  /// The bond status alone.
  static thmc::BondStatus status(const double *slot) {
    const std::ptrdiff_t at = Compact ? compact_status_offset : bond_status_offset;
    thmc::BondStatus b;
    std::memcpy(&b, reinterpret_cast<const char *>(slot) + at, sizeof b);
    return b;
  }
  /// Empties a slot (a zero record holds State{}).
  static void clear(double *slot) {
    std::memset(slot, 0, Compact ? PairThmc::CompactState::bytes() : sizeof(State));
  }
};

inline thmc::Vec3<double> vec(const double *a) { return {a[0], a[1], a[2]}; }

// pair_coeff keywords, in restart-file order: the library's keys of the law's parameters
// (thmc/keys.hpp: particle.*, bond.*), so names, units and checks are the library's.
using Coeff = thmc::ParameterKey<thmc::ContactParameters<double>>;

inline const std::vector<Coeff> &coeffs_table() {
  static const std::vector<Coeff> table =
      thmc::parameter_keys<double>(static_cast<const thmc::ContactParameters<double> *>(nullptr));
  return table;
}

inline Fix *fix_neigh_history_thmc_creator(LAMMPS *lmp, int narg, char **arg) {
  return new FixNeighHistoryThmc(lmp, narg, arg);
}

inline const char *const custom_names[3] = {"thmc_temperature", "thmc_pore_pressure", "thmc_salinity"};

// pair_style thmc normalisation: the keyword's values are the library's names (thmc::EnumTable);
// the restart settings store the index in that table (0 published, 1 exact, 2 geometric), fixed by
// the file format.
using Normalisations = thmc::EnumTable<thmc::Normalisation>;
static_assert(Normalisations::values.size() == 3 && Normalisations::values[0].value == thmc::Normalisation::published &&
                  Normalisations::values[1].value == thmc::Normalisation::exact &&
                  Normalisations::values[2].value == thmc::Normalisation::geometric,
              "pair thmc: the restart settings' normalisation index is fixed by the file format");

inline int normalisation_index(thmc::Normalisation n) {
  int k = 0;
  while (k < 2 && Normalisations::values[k].value != n) ++k;
  return k;
}


/// Every pair (i, j) of this rank's neighbor list, in the list's order: f(i, j, jj), jj the index
/// of j among i's neighbors (the pair's history is fix neigh/history's firstvalue[i][slot_doubles()
/// * jj], its flag firstflag[i][jj]).
template <class F>
void for_each_listed_pair(const NeighList *list, F &&f) {
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) f(i, list->firstneigh[i][jj] & NEIGHMASK, jj);
  }
}

/// The same with each pair's history slot and flag: f(i, j, slot, flag), the slots `stride`
/// doubles apart (PairThmc::slot_doubles()). (The contact loop, PairThmc::step_contacts, walks the
/// list itself, over its arrays held in locals.)
template <class F>
void for_each_listed_slot(const NeighList *list, FixNeighHistoryThmc *history, int stride, F &&f) {
  for_each_listed_pair(list, [&](int i, int j, int jj) {
    f(i, j, &history->firstvalue[i][stride * jj], &history->firstflag[i][jj]);
  });
}

}  // namespace pair_thmc_detail
}  // namespace LAMMPS_NS

#endif
