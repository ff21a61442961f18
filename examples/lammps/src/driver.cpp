// thmc_lmp: LAMMPS with thmc's styles registered, for LAMMPS builds without the PLUGIN package.
// Same command line as lmp (-in FILE, -var NAME VALUE, -log FILE, ...); serial or under mpirun.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "thmc_lammps.h"

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  thmc_register(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
