// Registers thmc's LAMMPS styles (every style of thmc_styles.h) with a LAMMPS
// instance, for LAMMPS builds without the PLUGIN package. Call it after creating the instance, before the input runs.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

void thmc_register(LAMMPS_NS::LAMMPS *lmp);
