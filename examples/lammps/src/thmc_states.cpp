// Command thmc/states (see thmc_states.h).
#include "thmc_states.h"

#include <cstring>
#include <string>

#include "error.h"
#include "force.h"
#include "pair_thmc.h"

using namespace LAMMPS_NS;

void ThmcStates::command(int narg, char **arg) {
  if (narg != 2 || (strcmp(arg[0], "write") != 0 && strcmp(arg[0], "read") != 0))
    error->all(FLERR, "thmc/states: expected 'thmc/states write FILE' or 'thmc/states read FILE'");
  auto *pair = dynamic_cast<PairThmc *>(force->pair_match("thmc", 1, 0));
  if (!pair) error->all(FLERR, "thmc/states needs pair_style thmc");
  if (strcmp(arg[0], "write") == 0)
    pair->write_states(arg[1]);
  else
    pair->read_states(arg[1]);
}
