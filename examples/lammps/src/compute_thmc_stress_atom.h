// compute thmc/stress/atom: the per-atom pair virial of pair thmc split into its bond and grain
// (particle) parts, paper eq. 25 per grain, in the convention of compute stress/atom.
//
//   compute ID group-ID thmc/stress/atom
//
// Per-atom array of 12 columns: 1-6 bond xx yy zz xy xz yz, 7-12 grain xx yy zz xy xz yz, in
// pressure*volume units with the sign of compute stress/atom (minus the per-atom virial: tension
// positive, Pa m^3 in units si). Each contact's virial (x_i - x_j)_a F_b goes half to each of its
// atoms; F is split into the bond force (thmc's ContactForces::bond_force_i) and the rest. Columns 1-6
// plus 7-12 equal `compute stress/atom NULL pair` of the same atom (to round-off); summed over the
// atoms, the diagonal columns are minus `compute pair thmc` 14-16 (bond) and 20-22 (grain) (those
// hold the symmetric part of the off-diagonal terms, these the upper triangle). Atoms outside the
// group get zeros. Divide by a per-atom volume (e.g. compute voronoi/atom) for a stress.
#pragma once

#include "compute_thmc_per_atom.h"

namespace LAMMPS_NS {

class ComputeThmcStressAtom : public ComputeThmcPerAtom {
 public:
  ComputeThmcStressAtom(class LAMMPS *, int, char **);
  void compute_peratom() override;
};

}  // namespace LAMMPS_NS
