// Command thmc/replay (see thmc_replay.h).
#include "thmc_replay.h"

#include <string>

#include "comm.h"
#include "error.h"
#include "force.h"
#include "pair_thmc.h"
#include "thmc_lammps_compat.h"
#include "utils.h"

using namespace LAMMPS_NS;

void ThmcReplay::command(int narg, char **arg) {
  if (narg != 1) error->all(FLERR, "thmc/replay: expected 'thmc/replay N' (N passes of each kernel)");
  const int passes = utils::inumeric(FLERR, arg[0], false, lmp);
  if (passes < 1) error->all(FLERR, "thmc/replay: N = " + std::string(arg[0]) + " passes: give at least 1");
  auto *pair = dynamic_cast<PairThmc *>(force->pair_match("thmc", 1, 0));
  if (!pair) error->all(FLERR, "thmc/replay needs pair_style thmc");
  const PairThmc::ReplayTimes mine = pair->replay(passes);
  // Core time per contact: every rank's seconds over all ranks' contacts.
  double local[3] = {mine.contacts, mine.batch_s, mine.scalar_s}, sum[3];
  MPI_Allreduce(local, sum, 3, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const double per = sum[0] > 0 ? 1e9 / sum[0] : 0.0;
    utils::logmesg(lmp, fmt::format("thmc/replay: {:.0f} contacts, {} passes: batch {:.1f} ns, scalar {:.1f} ns per contact "
                        "(medians)\n",
                   sum[0], passes, sum[1] * per, sum[2] * per));
  }
}
