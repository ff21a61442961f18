// The same styles as a LAMMPS plugin (LAMMPS built with the PLUGIN package): `plugin load thmc.so`
// registers every style of thmc_styles.h (pair_style thmc, fix thmc/form, compute thmc/stress/atom,
// compute thmc/energy/atom and the commands thmc/states and thmc/replay).
#include "lammpsplugin.h"
#include "thmc_styles.h"
#include "version.h"

using namespace LAMMPS_NS;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc) {
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  struct Register {
    void *lmp, *handle;
    lammpsplugin_regfunc register_plugin;
    lammpsplugin_t plugin(const char *style, const char *name, const char *info) const {
      lammpsplugin_t p;
      p.version = LAMMPS_VERSION;
      p.style = style;
      p.name = name;
      p.info = info;
      p.author = "thmc";
      p.handle = handle;
      return p;
    }
    void operator()(const char *name, const char *info, Pair *(*creator)(LAMMPS *)) const {
      lammpsplugin_t p = plugin("pair", name, info);
      p.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(creator);
      (*register_plugin)(&p, lmp);
    }
    void operator()(const char *name, const char *info, Fix *(*creator)(LAMMPS *, int, char **)) const {
      lammpsplugin_t p = plugin("fix", name, info);
      p.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(creator);
      (*register_plugin)(&p, lmp);
    }
    void operator()(const char *name, const char *info, Compute *(*creator)(LAMMPS *, int, char **)) const {
      lammpsplugin_t p = plugin("compute", name, info);
      p.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(creator);
      (*register_plugin)(&p, lmp);
    }
    void operator()(const char *name, const char *info, Command *(*creator)(LAMMPS *)) const {
      lammpsplugin_t p = plugin("command", name, info);
      p.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(creator);
      (*register_plugin)(&p, lmp);
    }
  };
  thmc_styles::for_each_style(Register{lmp, handle, register_plugin});
}
