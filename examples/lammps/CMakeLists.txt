# thmc in LAMMPS: pair_style thmc, fix thmc/form and compute thmc/stress/atom; as a plugin
# (thmc.so, `plugin load`) where LAMMPS has the PLUGIN package, and in a driver (thmc_lmp) that
# registers them in any LAMMPS; the tests.
#   current LAMMPS (install-lammps.sh builds 4 Feb 2025 with PLUGIN, GRANULAR, BPM, MPI):
#     cmake -S examples/lammps -B build/lammps2025 -DLAMMPS_ROOT=$(examples/lammps/install-lammps.sh --print-prefix)
#   Debian 12's LAMMPS (29 Sep 2021, no PLUGIN; install-deps.sh):
#     cmake -S examples/lammps -B build/lammps
#   then cmake --build <dir> -j2 && ctest --test-dir <dir>
# or from the thmc tree: add_subdirectory(lammps) in examples/CMakeLists.txt.
# LAMMPS is found by find_package(LAMMPS) (LAMMPS_ROOT, CMAKE_PREFIX_PATH or the system's); its
# source headers are taken from <prefix>/src when there, else from THMC_LAMMPS_SOURCE_DIR.
cmake_minimum_required(VERSION 3.16)
project(thmc_lammps LANGUAGES CXX)

option(THMC_LAMMPS_PLUGIN "Build thmc as a LAMMPS plugin (where LAMMPS has the PLUGIN package)" ON)

include(CTest)

# ---- thmc itself: the parent project's target, an installed thmc, or the headers of this tree ----
if(NOT TARGET thmc::thmc)
  find_package(thmc CONFIG QUIET)
  if(NOT thmc_FOUND)
    add_library(thmc_headers INTERFACE)
    target_include_directories(thmc_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
    target_compile_features(thmc_headers INTERFACE cxx_std_17)
    add_library(thmc::thmc ALIAS thmc_headers)
  endif()
endif()

# ---- LAMMPS: skipped, with the reason as a test that says so, when it is missing -----------------
find_package(LAMMPS CONFIG QUIET)
set(_thmc_default_source "${CMAKE_CURRENT_SOURCE_DIR}/../../build/lammps-src/src")
if(LAMMPS_FOUND)
  get_filename_component(_thmc_lammps_prefix "${LAMMPS_DIR}/../../.." ABSOLUTE)
  if(EXISTS "${_thmc_lammps_prefix}/src/neigh_request.h")
    set(_thmc_default_source "${_thmc_lammps_prefix}/src")  # install-lammps.sh's layout
  endif()
endif()
set(THMC_LAMMPS_SOURCE_DIR "${_thmc_default_source}" CACHE PATH
    "LAMMPS source headers of the LAMMPS found (src/ of its sources: <prefix>/src for install-lammps.sh, build/lammps-src/src from install-deps.sh)")
set(_thmc_lammps_missing "")
if(NOT LAMMPS_FOUND)
  set(_thmc_lammps_missing "LAMMPS not found (find_package(LAMMPS); pass -DLAMMPS_ROOT=<prefix>)")
elseif(NOT EXISTS "${THMC_LAMMPS_SOURCE_DIR}/GRANULAR/pair_gran_hooke_history.h"
       OR NOT EXISTS "${THMC_LAMMPS_SOURCE_DIR}/neigh_request.h"
       OR NOT EXISTS "${THMC_LAMMPS_SOURCE_DIR}/version.h")
  set(_thmc_lammps_missing "LAMMPS source headers not found in THMC_LAMMPS_SOURCE_DIR=${THMC_LAMMPS_SOURCE_DIR}")
endif()
if(NOT _thmc_lammps_missing)
  # The headers must be those of the library found: their version.h date against LAMMPS_VERSION.
  file(STRINGS "${THMC_LAMMPS_SOURCE_DIR}/version.h" _thmc_vline REGEX "define LAMMPS_VERSION \"")
  string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _thmc_vmatch "${_thmc_vline}")
  set(_thmc_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _thmc_months "${CMAKE_MATCH_2}" _thmc_month)
  math(EXPR _thmc_month "${_thmc_month} + 1")
  math(EXPR THMC_LAMMPS_VERSION_NUMBER "${CMAKE_MATCH_3} * 10000 + ${_thmc_month} * 100 + ${CMAKE_MATCH_1}")
  string(REGEX MATCH "^[0-9]+" _thmc_lib_version "${LAMMPS_VERSION}")
  if(_thmc_lib_version AND NOT _thmc_lib_version EQUAL THMC_LAMMPS_VERSION_NUMBER)
    set(_thmc_lammps_missing "the source headers in ${THMC_LAMMPS_SOURCE_DIR} are of LAMMPS ${THMC_LAMMPS_VERSION_NUMBER}, the library found (${LAMMPS_DIR}) is ${LAMMPS_VERSION}")
  endif()
endif()
if(_thmc_lammps_missing)
  message(STATUS "thmc LAMMPS adapter skipped: ${_thmc_lammps_missing}; run examples/lammps/install-lammps.sh (or install-deps.sh)")
  if(BUILD_TESTING)
    add_test(NAME thmc_lammps_skipped
             COMMAND ${CMAKE_COMMAND} -E echo
                     "SKIPPED: ${_thmc_lammps_missing}; run examples/lammps/install-lammps.sh (current LAMMPS, plugin) or install-deps.sh (Debian's) to test the LAMMPS adapter")
    set_tests_properties(thmc_lammps_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endif()
  return()
endif()
message(STATUS "thmc LAMMPS adapter: LAMMPS ${LAMMPS_VERSION} (${LAMMPS_DIR}), source headers ${THMC_LAMMPS_SOURCE_DIR}")

# The lmp executable of that LAMMPS (the plugin tests run it), and whether it has PLUGIN.
find_program(THMC_LAMMPS_EXECUTABLE NAMES lmp lmp_mpi lmp_serial HINTS "${_thmc_lammps_prefix}/bin" NO_DEFAULT_PATH)
if(NOT THMC_LAMMPS_EXECUTABLE)
  find_program(THMC_LAMMPS_EXECUTABLE NAMES lmp lmp_mpi lmp_serial)
endif()
set(_thmc_lmp_has_plugin OFF)
if(THMC_LAMMPS_EXECUTABLE)
  execute_process(COMMAND ${THMC_LAMMPS_EXECUTABLE} -h OUTPUT_VARIABLE _thmc_lmp_help ERROR_QUIET RESULT_VARIABLE _thmc_rc)
  string(REGEX MATCH "Installed packages:.*List of individual style" _thmc_pkg_block "${_thmc_lmp_help}")
  if(_thmc_pkg_block MATCHES "[ \n]PLUGIN[ \n]")
    set(_thmc_lmp_has_plugin ON)
  endif()
  set(_thmc_lmp_has_bpm OFF)
  if(_thmc_pkg_block MATCHES "[ \n]BPM[ \n]")
    set(_thmc_lmp_has_bpm ON)
  endif()
endif()

# Warnings as errors for the adapter's own code; LAMMPS's headers are system headers.
set(_thmc_lammps_warnings -Wall -Wextra -Wpedantic -Werror)
# The adapter for this machine's widest vectors (AVX-512: the batched kernel's 8 doubles), without
# floating-point contraction so that the batch and scalar kernels stay bit-identical.
option(THMC_LAMMPS_NATIVE "Build the adapter with -march=native -ffp-contract=off" OFF)
if(THMC_LAMMPS_NATIVE)
  add_compile_options(-march=native -ffp-contract=off)
endif()
if(THMC_SANITIZE)  # the thmc option: AddressSanitizer + UBSan on the adapter (not on LAMMPS itself)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The styles' sources, for the linked-in form and the plugin alike.
# pair thmc in four files by job: the force computation (pair_thmc.cpp), the environment and bonds,
# the settings and coefficients, the restart files.
set(THMC_LAMMPS_STYLE_SOURCES src/pair_thmc.cpp src/pair_thmc_bonds.cpp src/pair_thmc_settings.cpp
                              src/pair_thmc_restart.cpp src/pair_thmc_states.cpp src/thmc_states.cpp
                              src/pair_thmc_replay.cpp src/thmc_replay.cpp
                              src/fix_thmc_form.cpp src/compute_thmc_per_atom.cpp
                              src/compute_thmc_stress_atom.cpp src/compute_thmc_energy_atom.cpp)
add_library(thmc_lammps_styles OBJECT ${THMC_LAMMPS_STYLE_SOURCES} src/thmc_register.cpp)
target_compile_definitions(thmc_lammps_styles PUBLIC THMC_LAMMPS_VERSION_NUMBER=${THMC_LAMMPS_VERSION_NUMBER})
set_target_properties(thmc_lammps_styles PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(thmc_lammps_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(thmc_lammps_styles SYSTEM PUBLIC ${THMC_LAMMPS_SOURCE_DIR})
target_link_libraries(thmc_lammps_styles PUBLIC thmc::thmc LAMMPS::lammps)
target_compile_options(thmc_lammps_styles PRIVATE ${_thmc_lammps_warnings})
target_compile_features(thmc_lammps_styles PUBLIC cxx_std_17)
# LAMMPS's own include directory as a system directory too (it is under /usr/include for Debian).
get_target_property(_lammps_inc LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(thmc_lammps_styles SYSTEM PUBLIC ${_lammps_inc})

add_executable(thmc_lmp src/driver.cpp)
target_link_libraries(thmc_lmp PRIVATE thmc_lammps_styles)
target_compile_options(thmc_lmp PRIVATE ${_thmc_lammps_warnings})

# ---- the plugin form (LAMMPS built with PLUGIN): thmc.so for `plugin load` -------------------------
if(THMC_LAMMPS_PLUGIN)
  if(_thmc_lmp_has_plugin AND EXISTS "${THMC_LAMMPS_SOURCE_DIR}/lammpsplugin.h")
    add_library(thmc_plugin MODULE src/thmc_plugin.cpp ${THMC_LAMMPS_STYLE_SOURCES})
    set_target_properties(thmc_plugin PROPERTIES PREFIX "" OUTPUT_NAME thmc)
    target_include_directories(thmc_plugin PRIVATE src)
    target_include_directories(thmc_plugin SYSTEM PRIVATE ${THMC_LAMMPS_SOURCE_DIR} ${_lammps_inc})
    target_compile_definitions(thmc_plugin PRIVATE THMC_LAMMPS_VERSION_NUMBER=${THMC_LAMMPS_VERSION_NUMBER})
    target_link_libraries(thmc_plugin PRIVATE thmc::thmc LAMMPS::lammps)
    target_compile_options(thmc_plugin PRIVATE ${_thmc_lammps_warnings})
    target_compile_features(thmc_plugin PRIVATE cxx_std_17)
    set(THMC_LAMMPS_HAS_PLUGIN ON)
    message(STATUS "thmc LAMMPS plugin: thmc.so for ${THMC_LAMMPS_EXECUTABLE}")
  else()
    message(STATUS "thmc LAMMPS plugin not built: this LAMMPS (${THMC_LAMMPS_EXECUTABLE}) has no PLUGIN package")
  endif()
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
