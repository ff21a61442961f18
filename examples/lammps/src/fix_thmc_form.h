// fix thmc/form: hydrate bonds form among the pairs of the fix group that satisfy the library's
// predicate (thmc::forms_bond: g <= m_cri w_MH) at the next force evaluation of pair thmc, once.
//
//   fix ID group-ID thmc/form
//
// Issue it where the hydrate forms (typically before the run that follows a settling run). Pairs
// whose bond broke do not re-form; intact bonds are kept. The fix does nothing afterwards.
#pragma once

#include "fix.h"

namespace LAMMPS_NS {

class FixThmcForm : public Fix {
 public:
  FixThmcForm(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
};

}  // namespace LAMMPS_NS
