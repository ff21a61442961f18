# thmc in LAMMPS: pair_style thmc + fix thmc/form, a driver (thmc_lmp) that registers them in a
# LAMMPS without the PLUGIN package, the same styles as a plugin where LAMMPS has PLUGIN, and the
# tests. Standalone:   cmake -S examples/lammps -B build/lammps && cmake --build build/lammps && ctest --test-dir build/lammps
# or from the thmc tree: add_subdirectory(lammps) in examples/CMakeLists.txt.
# Needs LAMMPS (find_package(LAMMPS)) and its source headers: examples/lammps/install-deps.sh.
cmake_minimum_required(VERSION 3.16)
project(thmc_lammps LANGUAGES CXX)

set(THMC_LAMMPS_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../build/lammps-src/src" CACHE PATH
    "LAMMPS source headers of the installed version (src/ of its source package; install-deps.sh puts them there)")
option(THMC_LAMMPS_PLUGIN "Also build thmc as a LAMMPS plugin (where LAMMPS has the PLUGIN package)" ON)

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
set(_thmc_lammps_missing "")
if(NOT LAMMPS_FOUND)
  set(_thmc_lammps_missing "LAMMPS not found (find_package(LAMMPS))")
elseif(NOT EXISTS "${THMC_LAMMPS_SOURCE_DIR}/GRANULAR/pair_gran_hooke_history.h"
       OR NOT EXISTS "${THMC_LAMMPS_SOURCE_DIR}/neigh_request.h")
  set(_thmc_lammps_missing "LAMMPS source headers not found in THMC_LAMMPS_SOURCE_DIR=${THMC_LAMMPS_SOURCE_DIR}")
endif()
if(_thmc_lammps_missing)
  message(STATUS "thmc LAMMPS adapter skipped: ${_thmc_lammps_missing}; run examples/lammps/install-deps.sh")
  if(BUILD_TESTING)
    add_test(NAME thmc_lammps_skipped
             COMMAND ${CMAKE_COMMAND} -E echo
                     "SKIPPED: ${_thmc_lammps_missing}; run examples/lammps/install-deps.sh to test the LAMMPS adapter")
    set_tests_properties(thmc_lammps_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endif()
  return()
endif()
message(STATUS "thmc LAMMPS adapter: LAMMPS ${LAMMPS_VERSION}, source headers ${THMC_LAMMPS_SOURCE_DIR}")

# Warnings as errors for the adapter's own code; LAMMPS's headers are system headers.
set(_thmc_lammps_warnings -Wall -Wextra -Wpedantic -Werror)
if(THMC_SANITIZE)  # the thmc option: AddressSanitizer + UBSan on the adapter (not on LAMMPS itself)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(thmc_lammps_styles OBJECT src/pair_thmc.cpp src/fix_thmc_form.cpp src/thmc_register.cpp)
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

# ---- the plugin form (LAMMPS >= 2022 built with PLUGIN) ------------------------------------------
if(THMC_LAMMPS_PLUGIN)
  find_file(_thmc_lammpsplugin_h lammpsplugin.h PATHS ${_lammps_inc} NO_DEFAULT_PATH)
  if(_thmc_lammpsplugin_h)
    add_library(thmc_plugin MODULE src/thmc_plugin.cpp src/pair_thmc.cpp src/fix_thmc_form.cpp)
    set_target_properties(thmc_plugin PROPERTIES PREFIX "" OUTPUT_NAME thmc)
    target_include_directories(thmc_plugin PRIVATE src)
    target_include_directories(thmc_plugin SYSTEM PRIVATE ${THMC_LAMMPS_SOURCE_DIR} ${_lammps_inc})
    target_link_libraries(thmc_plugin PRIVATE thmc::thmc LAMMPS::lammps)
    target_compile_features(thmc_plugin PRIVATE cxx_std_17)
    set(THMC_LAMMPS_HAS_PLUGIN ON)
  else()
    message(STATUS "thmc LAMMPS plugin not built: this LAMMPS has no PLUGIN package (lammpsplugin.h)")
  endif()
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
