# The reference DEM's core sources, listed once: examples/dem/CMakeLists.txt builds them into
# thmc_dem_core, and the LAMMPS adapter's tests (examples/lammps/tests) into the DEM they pass
# contact states to.
set(THMC_DEM_CORE_SOURCES
  src/config.cpp src/physics.cpp src/protocol.cpp src/checkpoint.cpp src/analysis.cpp src/output.cpp src/size_effect.cpp
  src/environment.cpp src/vtk.cpp)
