// The same styles as a LAMMPS plugin (LAMMPS built with the PLUGIN package): `plugin load thmc.so`
// registers pair_style thmc, fix thmc/form, compute thmc/stress/atom and compute thmc/energy/atom.
#include "compute_thmc_energy_atom.h"
#include "compute_thmc_stress_atom.h"
#include "fix_thmc_form.h"
#include "lammpsplugin.h"
#include "pair_thmc.h"
#include "thmc_replay.h"
#include "thmc_states.h"
#include "version.h"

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

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc) {
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "thmc";
  plugin.info = "thmc bonded contact law for methane-hydrate-bearing sediments";
  plugin.author = "thmc";
  plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(&pair_thmc_creator);
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "thmc/form";
  plugin.info = "forms thmc hydrate bonds once";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(&fix_thmc_form_creator);
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "thmc/stress/atom";
  plugin.info = "per-atom bond and grain virial of pair thmc";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(&compute_thmc_stress_atom_creator);
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "thmc/energy/atom";
  plugin.info = "per-atom stored and dissipated energy of pair thmc (energy yes)";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(&compute_thmc_energy_atom_creator);
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "thmc/states";
  plugin.info = "writes and reads pair thmc's contact states as portable text";
  plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(&thmc_states_creator);
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "thmc/replay";
  plugin.info = "times the library's kernels on pair thmc's own contacts (a benchmark)";
  plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(&thmc_replay_creator);
  (*register_plugin)(&plugin, lmp);
}
