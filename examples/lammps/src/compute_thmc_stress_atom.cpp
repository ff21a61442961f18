// compute thmc/stress/atom: see compute_thmc_stress_atom.h.
#include "compute_thmc_stress_atom.h"

#include "error.h"
#include "force.h"
#include "pair_thmc.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeThmcStressAtom::ComputeThmcStressAtom(LAMMPS *lmp, int narg, char **arg)
    : ComputeThmcPerAtom(lmp, narg, arg, "thmc/stress/atom", PairThmc::split_columns) {
  pressatomflag = 1;  // the integrator then asks the pair for per-atom virials on the steps this is used
  timeflag = 1;
}

void ComputeThmcStressAtom::compute_peratom() {
  invoked_peratom = update->ntimestep;
  if (update->vflag_atom != invoked_peratom)
    error->all(FLERR, "compute thmc/stress/atom: per-atom virial was not tallied on the needed time step");
  collect(pair->atom_virial_split(), -force->nktv2p);  // compute stress/atom: minus the virial, pressure*volume
}
