// thmc_register: inserts the creators of thmc's styles into the instance's style maps.
#include "thmc_lammps.h"

#include "compute_thmc_energy_atom.h"
#include "compute_thmc_stress_atom.h"
#include "fix_thmc_form.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair_thmc.h"
#include "input.h"
#include "thmc_replay.h"
#include "thmc_states.h"

using namespace LAMMPS_NS;

namespace {
Pair *pair_thmc_creator(LAMMPS *lmp) { return new PairThmc(lmp); }
Fix *fix_thmc_form_creator(LAMMPS *lmp, int narg, char **arg) { return new FixThmcForm(lmp, narg, arg); }
Compute *compute_thmc_stress_atom_creator(LAMMPS *lmp, int narg, char **arg) {
  return new ComputeThmcStressAtom(lmp, narg, arg);
}
Compute *compute_thmc_energy_atom_creator(LAMMPS *lmp, int narg, char **arg) {
  return new ComputeThmcEnergyAtom(lmp, narg, arg);
}
Command *thmc_states_creator(LAMMPS *lmp) { return new ThmcStates(lmp); }
Command *thmc_replay_creator(LAMMPS *lmp) { return new ThmcReplay(lmp); }
}  // namespace

void thmc_register(LAMMPS *lmp) {
  (*lmp->force->pair_map)["thmc"] = &pair_thmc_creator;
  (*lmp->modify->fix_map)["thmc/form"] = &fix_thmc_form_creator;
  (*lmp->modify->compute_map)["thmc/stress/atom"] = &compute_thmc_stress_atom_creator;
  (*lmp->modify->compute_map)["thmc/energy/atom"] = &compute_thmc_energy_atom_creator;
  (*lmp->input->command_map)["thmc/states"] = &thmc_states_creator;
  (*lmp->input->command_map)["thmc/replay"] = &thmc_replay_creator;
}
