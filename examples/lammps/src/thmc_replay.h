// Command thmc/replay: the library's kernels, batch and scalar, on pair thmc's own contacts (those
// its contact loop would step now, in its list's order) from plain arrays, timed: what the loop
// would cost with nothing but the kernel, its gather from the atom arrays and its scatter.
//   thmc/replay N      N passes of each kernel, interleaved; prints the medians per contact
// Nothing of the simulation changes (the states stepped are copies). A benchmark (bench2025.sh).
#ifndef LMP_THMC_REPLAY_H
#define LMP_THMC_REPLAY_H

#include "command.h"

namespace LAMMPS_NS {

class ThmcReplay : public Command {
 public:
  explicit ThmcReplay(class LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override;
};

}  // namespace LAMMPS_NS

#endif
