// compute thmc/energy/atom: see compute_thmc_energy_atom.h.
#include "compute_thmc_energy_atom.h"

#include "error.h"
#include "pair_thmc.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeThmcEnergyAtom::ComputeThmcEnergyAtom(LAMMPS *lmp, int narg, char **arg)
    : ComputeThmcPerAtom(lmp, narg, arg, "thmc/energy/atom", PairThmc::energy_columns) {}

void ComputeThmcEnergyAtom::init() {
  ComputeThmcPerAtom::init();
  if (!pair->energy_budget())
    error->all(FLERR, "compute thmc/energy/atom needs the energy budget: pair_style thmc ... energy yes");
}

void ComputeThmcEnergyAtom::compute_peratom() {
  invoked_peratom = update->ntimestep;
  collect(pair->atom_energy(), 1.0);
}
