// See compute_thmc_per_atom.h.
#include "compute_thmc_per_atom.h"

#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_thmc.h"
#include "thmc_lammps_compat.h"

using namespace LAMMPS_NS;

ComputeThmcPerAtom::ComputeThmcPerAtom(LAMMPS *lmp, int narg, char **arg, const char *style_name, int width)
    : Compute(lmp, narg, arg), style(style_name), columns(width) {
  if (narg != 3)
    error->all(FLERR, std::string("Illegal compute ") + style + " command: compute ID group-ID " + style);
  peratom_flag = 1;
  size_peratom_cols = columns;
  comm_reverse = columns;
}

ComputeThmcPerAtom::~ComputeThmcPerAtom() { memory->destroy(values); }

void ComputeThmcPerAtom::init() {
  pair = dynamic_cast<PairThmc *>(force->pair_match("thmc", 1, 0));
  if (pair == nullptr) error->all(FLERR, std::string("compute ") + style + " needs pair_style thmc");
  if (!force->newton_pair) error->all(FLERR, std::string("compute ") + style + " needs newton pair on (as pair thmc)");
}

void ComputeThmcPerAtom::collect(double **from, double scale) {
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, columns, "thmc/per/atom:values");
    array_atom = values;
  }
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < columns; k++) values[i][k] = from ? from[i][k] : 0.0;
  thmc_compat::reverse_comm(comm, this);  // ghost atoms' halves to their owners (newton on)
  int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < columns; k++) values[i][k] = (mask[i] & groupbit) ? scale * values[i][k] : 0.0;
}

int ComputeThmcPerAtom::pack_reverse_comm(int n, int first, double *buf) {
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < columns; k++) buf[m++] = values[i][k];
  return m;
}

void ComputeThmcPerAtom::unpack_reverse_comm(int n, int *list, double *buf) {
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < columns; k++) values[list[i]][k] += buf[m++];
}

double ComputeThmcPerAtom::memory_usage() { return static_cast<double>(nmax) * columns * sizeof(double); }
