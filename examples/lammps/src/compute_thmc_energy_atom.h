// compute thmc/energy/atom: per-atom energy of pair thmc's contacts, for `pair_style thmc ... energy
// yes` (the library's energy budget, docs/physics.md section 16): what a thermal model takes as the
// heat each grain receives.
//
//   compute ID group-ID thmc/energy/atom
//
// Per-atom array of 7 columns (J; half of each contact to each of its atoms): 1 the elastic energy
// stored in the atom's contacts now; 2-7 what they dissipated in the last step: sliding, rolling,
// twisting, damping (0: pair thmc composes no dashpots), breakage (released by bonds that broke),
// stiffness_change (0 for the linear grains). Summed over the atoms, column 1 is the pair energy
// (thermo evdwl) and columns 2-7 the change over the step of `compute pair thmc` 27-32. Atoms
// outside the group get zeros.
#pragma once

#include "compute_thmc_per_atom.h"

namespace LAMMPS_NS {

class ComputeThmcEnergyAtom : public ComputeThmcPerAtom {
 public:
  ComputeThmcEnergyAtom(class LAMMPS *, int, char **);
  void init() override;
  void compute_peratom() override;
};

}  // namespace LAMMPS_NS
