// fix NEIGH_HISTORY/THMC: fix neigh/history as pair thmc uses it, with one repair for LAMMPS
// versions before the fix of lammps/lammps#3022 (such as 29 Sep 2021): the write_restart command
// migrates atoms and rebuilds ghosts, then fix neigh/history's write_restart() copied the history
// out of a neighbor list whose ghost indices no longer matched, so bonds with ghost partners lost
// their state in the file. Here the copy is skipped when the per-atom copy is already current
// (made by post_run() with nothing computed since), which is exactly the write_restart-between-
// runs case; periodic restart files written inside a run still copy, from a consistent list.
// Created by pair thmc itself; not for input scripts.
//
// Its global restart record says how many doubles of history each contact has (the size of the
// pair's contact state): a restart file whose history has another length is refused when the fix is
// created (that is, where pair thmc sets the history size up), before any per-contact value is read,
// and every atom's per-contact record is checked against that length as it is read.
#pragma once

#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "pair_thmc.h"

namespace LAMMPS_NS {

class FixNeighHistoryThmc : public FixNeighHistory {
 public:
  FixNeighHistoryThmc(class LAMMPS *lmp, int narg, char **arg) : FixNeighHistory(lmp, narg, arg) {}
  void post_neighbor() override {
    FixNeighHistory::post_neighbor();
    saved = false;
  }
  void post_run() override {
    FixNeighHistory::post_run();
    saved = true;
  }
  void write_restart(FILE *fp) override {
    if (!saved) pre_exchange();
    if (comm->me == 0) {
      char record[record_size] = {};
      std::memcpy(record, record_tag, sizeof record_tag);
      std::memcpy(record + sizeof record_tag, &dnum, sizeof dnum);
      const int size = record_size;
      fwrite(&size, sizeof(int), 1, fp);
      fwrite(record, 1, sizeof record, fp);
    }
  }
  void restart(char *buf) override {
    if (std::memcmp(buf, record_tag, sizeof record_tag) != 0)
      error->all(FLERR, where() + "its fix neigh/history record is not one of pair thmc (written by an older pair "
                                  "thmc, or damaged)");
    int stored = 0;
    std::memcpy(&stored, buf + sizeof record_tag, sizeof stored);
    if (stored != dnum)
      error->all(FLERR, where() + "per-contact history (fix neigh/history) of " + std::to_string(stored) +
                            " values per contact, this pair stores " + std::to_string(dnum) +
                            " (its contact state with its storage setting): it cannot be read");
  }
  /// Before the base reads atom i's partners: the record must hold npartner * (1 + dnum) values.
  void unpack_restart(int i, int nth) override {
    const double *extra = atom->extra[i];
    int m = 0;
    for (int k = 0; k < nth; k++) m += static_cast<int>(extra[m]);
    const int size = static_cast<int>(extra[m]), partners = static_cast<int>(extra[m + 1]);
    if (partners < 0 || size != 2 + partners * (1 + dnum))
      error->one(FLERR, where() + "per-contact history of atom " + std::to_string(atom->tag[i]) +
                            " holds " + std::to_string(size - 2) + " values for " + std::to_string(partners) +
                            " partners, expected " + std::to_string(1 + dnum) + " per partner: it cannot be read");
    FixNeighHistory::unpack_restart(i, nth);
  }
  /// The pair style changed the history in the neighbor list (the per-atom copy is stale).
  void changed() { saved = false; }
  /// Doubles of history per contact (pair thmc's slot: its State, or its compact record).
  int values_per_contact() const { return dnum; }

 private:
  // "pair thmc: restart file 'NAME': " (the name as pair thmc's read_restart saw it)
  std::string where() const {
    auto *p = dynamic_cast<PairThmc *>(force->pair_match("thmc", 0));
    const std::string file = p && !p->restart_file.empty() ? p->restart_file : "(read by read_restart)";
    return "pair thmc: restart file '" + file + "': ";
  }
  static constexpr char record_tag[8] = {'T', 'H', 'M', 'C', 'H', 'I', 'S', 'T'};
  static constexpr int record_size = 16;  // the tag, dnum, 4 bytes of zeros
  bool saved = false;
};

}  // namespace LAMMPS_NS
