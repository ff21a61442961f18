// thmc_register: inserts the creators of thmc's styles (thmc_styles.h) into the instance's style maps.
#include "thmc_lammps.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "thmc_styles.h"

using namespace LAMMPS_NS;

void thmc_register(LAMMPS *lmp) {
  struct Insert {
    LAMMPS *lmp;
    void operator()(const char *name, const char *, Pair *(*creator)(LAMMPS *)) const {
      (*lmp->force->pair_map)[name] = creator;
    }
    void operator()(const char *name, const char *, Fix *(*creator)(LAMMPS *, int, char **)) const {
      (*lmp->modify->fix_map)[name] = creator;
    }
    void operator()(const char *name, const char *, Compute *(*creator)(LAMMPS *, int, char **)) const {
      (*lmp->modify->compute_map)[name] = creator;
    }
    void operator()(const char *name, const char *, Command *(*creator)(LAMMPS *)) const {
      (*lmp->input->command_map)[name] = creator;
    }
  };
  thmc_styles::for_each_style(Insert{lmp});
}
