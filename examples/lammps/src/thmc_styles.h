// The styles thmc adds to LAMMPS, listed once: thmc_register.cpp puts them into an instance's style
// maps (the driver thmc_lmp, for a LAMMPS without PLUGIN), thmc_plugin.cpp registers them as a
// plugin (thmc.so). Internal to the adapter.
#ifndef LMP_THMC_STYLES_H
#define LMP_THMC_STYLES_H

#include "compute_thmc_energy_atom.h"
#include "compute_thmc_stress_atom.h"
#include "fix_thmc_form.h"
#include "pair_thmc.h"
#include "thmc_replay.h"
#include "thmc_states.h"

namespace LAMMPS_NS {
namespace thmc_styles {

template <class T> Pair *pair(LAMMPS *lmp) { return new T(lmp); }
template <class T> Fix *fix(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }
template <class T> Compute *compute(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }
template <class T> Command *command(LAMMPS *lmp) { return new T(lmp); }

/// Calls visit(name, info, creator) for every style; the creator's type says its kind (a pair,
/// fix, compute or command creator).
template <class V>
void for_each_style(V &&visit) {
  visit("thmc", "thmc bonded contact law for methane-hydrate-bearing sediments", &pair<PairThmc>);
  visit("thmc/form", "forms thmc hydrate bonds once", &fix<FixThmcForm>);
  visit("thmc/stress/atom", "per-atom bond and grain virial of pair thmc", &compute<ComputeThmcStressAtom>);
  visit("thmc/energy/atom", "per-atom stored and dissipated energy of pair thmc (energy yes)",
        &compute<ComputeThmcEnergyAtom>);
  visit("thmc/states", "writes and reads pair thmc's contact states as portable text", &command<ThmcStates>);
  visit("thmc/replay", "times the library's kernels on pair thmc's own contacts (a benchmark)",
        &command<ThmcReplay>);
}

}  // namespace thmc_styles
}  // namespace LAMMPS_NS

#endif
