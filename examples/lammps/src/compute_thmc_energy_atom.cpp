// compute thmc/energy/atom: see compute_thmc_energy_atom.h.
#include "compute_thmc_energy_atom.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_thmc.h"
#include "thmc_lammps_compat.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeThmcEnergyAtom::ComputeThmcEnergyAtom(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "Illegal compute thmc/energy/atom command: compute ID group-ID thmc/energy/atom");
  peratom_flag = 1;
  size_peratom_cols = PairThmc::energy_columns;
  comm_reverse = PairThmc::energy_columns;
}

ComputeThmcEnergyAtom::~ComputeThmcEnergyAtom() { memory->destroy(energy); }

void ComputeThmcEnergyAtom::init() {
  pair = dynamic_cast<PairThmc *>(force->pair_match("thmc", 1, 0));
  if (pair == nullptr) error->all(FLERR, "compute thmc/energy/atom needs pair_style thmc");
  if (!pair->energy_budget())
    error->all(FLERR, "compute thmc/energy/atom needs the energy budget: pair_style thmc ... energy yes");
  if (!force->newton_pair) error->all(FLERR, "compute thmc/energy/atom needs newton pair on (as pair thmc)");
}

void ComputeThmcEnergyAtom::compute_peratom() {
  invoked_peratom = update->ntimestep;
  const int ncol = PairThmc::energy_columns;
  if (atom->nmax > nmax) {
    memory->destroy(energy);
    nmax = atom->nmax;
    memory->create(energy, nmax, ncol, "thmc/energy/atom:energy");
    array_atom = energy;
  }
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **from = pair->atom_energy();
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < ncol; k++) energy[i][k] = from ? from[i][k] : 0.0;
  thmc_compat::reverse_comm(comm, this);  // ghost atoms' halves to their owners (newton on)
  int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    if (!(mask[i] & groupbit))
      for (int k = 0; k < ncol; k++) energy[i][k] = 0.0;
}

int ComputeThmcEnergyAtom::pack_reverse_comm(int n, int first, double *buf) {
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < PairThmc::energy_columns; k++) buf[m++] = energy[i][k];
  return m;
}

void ComputeThmcEnergyAtom::unpack_reverse_comm(int n, int *list, double *buf) {
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < PairThmc::energy_columns; k++) energy[list[i]][k] += buf[m++];
}

double ComputeThmcEnergyAtom::memory_usage() {
  return static_cast<double>(nmax) * PairThmc::energy_columns * sizeof(double);
}
