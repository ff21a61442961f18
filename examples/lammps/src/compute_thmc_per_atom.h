// What the per-atom computes of pair thmc share (compute thmc/stress/atom, thmc/energy/atom): a
// per-atom array that the pair fills during its force evaluation, half of each contact to each
// atom, copied here for the local and ghost atoms, the ghosts' rows summed into their owners
// (newton on), and zero for the atoms outside the group.
#pragma once

#include "compute.h"

namespace LAMMPS_NS {

class ComputeThmcPerAtom : public Compute {
 public:
  /// `style` names the compute in messages; `columns` is the width of its array.
  ComputeThmcPerAtom(class LAMMPS *, int narg, char **arg, const char *style, int columns);
  ~ComputeThmcPerAtom() override;
  void init() override;  ///< finds pair thmc; needs newton pair on
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 protected:
  /// Copies the pair's rows `from` (nullptr: zeros), sums the ghosts' rows into their owners and
  /// multiplies the group's rows by `scale`, zeroing the others'.
  void collect(double **from, double scale);
  class PairThmc *pair = nullptr;
  const char *style;

 private:
  int columns;
  int nmax = 0;
  double **values = nullptr;
};

}  // namespace LAMMPS_NS
