// fix thmc/form: see fix_thmc_form.h.
#include "fix_thmc_form.h"

#include "error.h"
#include "force.h"
#include "pair_thmc.h"

using namespace LAMMPS_NS;

FixThmcForm::FixThmcForm(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "Illegal fix thmc/form command: fix ID group-ID thmc/form");
  auto *pair = dynamic_cast<PairThmc *>(force->pair_match("thmc", 1, 0));
  if (pair == nullptr) error->all(FLERR, "fix thmc/form needs pair_style thmc to be defined first");
  pair->request_formation(groupbit);
}
