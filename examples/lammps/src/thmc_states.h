// Command thmc/states: contact states of pair thmc as portable text (thmc/state_text.hpp).
//   thmc/states write FILE    every listed pair's state (ids = atom tags)
//   thmc/states read FILE     states for the next run, put into their pairs' history at its setup
#ifndef LMP_THMC_STATES_H
#define LMP_THMC_STATES_H

#include "command.h"

namespace LAMMPS_NS {

class ThmcStates : public Command {
 public:
  explicit ThmcStates(class LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override;
};

}  // namespace LAMMPS_NS

#endif
