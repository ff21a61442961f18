// fix NEIGH_HISTORY/THMC: fix neigh/history as pair thmc uses it, with one repair for LAMMPS
// versions before the fix of lammps/lammps#3022 (such as 29 Sep 2021): the write_restart command
// migrates atoms and rebuilds ghosts, then fix neigh/history's write_restart() copied the history
// out of a neighbor list whose ghost indices no longer matched, so bonds with ghost partners lost
// their state in the file. Here the copy is skipped when the per-atom copy is already current
// (made by post_run() with nothing computed since), which is exactly the write_restart-between-
// runs case; periodic restart files written inside a run still copy, from a consistent list.
// Created by pair thmc itself; not for input scripts.
#pragma once

#include <cstdio>

#include "comm.h"
#include "fix_neigh_history.h"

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
      int size = 0;
      fwrite(&size, sizeof(int), 1, fp);
    }
  }
  /// The pair style changed the history in the neighbor list (the per-atom copy is stale).
  void changed() { saved = false; }

 private:
  bool saved = false;
};

}  // namespace LAMMPS_NS
