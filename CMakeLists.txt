cmake_minimum_required(VERSION 3.21)
# The version is written once, in include/thmc/config.hpp (THMC_VERSION_MAJOR / MINOR / PATCH).
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/thmc/config.hpp" _thmc_version_lines
     REGEX "^#define THMC_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "THMC_VERSION_${_part} ([0-9]+)" _thmc_match "${_thmc_version_lines}")
  set(_thmc_version_${_part} "${CMAKE_MATCH_1}")
  if(NOT _thmc_match)
    message(FATAL_ERROR "thmc: THMC_VERSION_${_part} not found in include/thmc/config.hpp")
  endif()
endforeach()
project(thmc VERSION ${_thmc_version_MAJOR}.${_thmc_version_MINOR}.${_thmc_version_PATCH} DESCRIPTION "THMC bond contact model for methane-hydrate-bearing sediments"
        LANGUAGES CXX)

# Everything but the library itself is built by default only when thmc is the top-level project.
option(THMC_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(THMC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(THMC_BUILD_EXAMPLES "Build the examples (reference DEM)" ${PROJECT_IS_TOP_LEVEL})
option(THMC_BUILD_PYTHON "Build the pybind11 extension module" OFF)
option(THMC_INSTALL "Generate the install and package-config rules" ${PROJECT_IS_TOP_LEVEL})
option(THMC_WERROR "Treat warnings as errors in thmc's own targets" ${PROJECT_IS_TOP_LEVEL})
option(THMC_SANITIZE "Build thmc's own targets with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)

# ---- the library: one header-only INTERFACE target ---------------------------------------------
add_library(thmc INTERFACE)
add_library(thmc::thmc ALIAS thmc)
target_include_directories(thmc INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(thmc INTERFACE cxx_std_17)

# Bit identity of the batched and the scalar law (thmc/batch.hpp) needs every a * b + c rounded
# twice: on FMA targets (-march=native, -mfma) that means -ffp-contract=off. Consumers link
# thmc::no_fp_contract to get it, or configure with THMC_NO_FP_CONTRACT=ON to give it to every
# user of thmc::thmc.
option(THMC_NO_FP_CONTRACT "Compile every consumer of thmc::thmc with -ffp-contract=off" OFF)
add_library(thmc_no_fp_contract INTERFACE)
add_library(thmc::no_fp_contract ALIAS thmc_no_fp_contract)
set_target_properties(thmc_no_fp_contract PROPERTIES EXPORT_NAME no_fp_contract)
target_compile_options(thmc_no_fp_contract INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang,IntelLLVM>:-ffp-contract=off>)
if(THMC_NO_FP_CONTRACT)
  target_link_libraries(thmc INTERFACE thmc_no_fp_contract)
endif()

# ---- flags for thmc's own targets (tests, benchmarks, examples); never exported ------------------
add_library(thmc_project_options INTERFACE)
target_compile_options(thmc_project_options INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${THMC_WERROR}>:-Werror>)
if(THMC_SANITIZE)
  target_compile_options(thmc_project_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(thmc_project_options INTERFACE -fsanitize=address,undefined)
endif()

# A package that only some parts need: found, or the part is skipped with one line, so that a
# configure with only a compiler and CMake builds and installs the library. THMC_REQUIRE_ALL (the
# test script sets it) turns a missing package into an error, so that no part is skipped unseen.
option(THMC_REQUIRE_ALL "Stop the configure when a package that a default part needs is missing" OFF)
function(thmc_optional_package found_var package part debian)
  find_package(${package} ${ARGN} QUIET)
  if(${package}_FOUND)
    set(${found_var} TRUE PARENT_SCOPE)
  elseif(THMC_REQUIRE_ALL)
    message(FATAL_ERROR "thmc: ${part} need ${package} (Debian: ${debian}), which is not found")
  else()
    message(STATUS "thmc: ${part} skipped: ${package} not found (Debian: ${debian})")
    set(${found_var} FALSE PARENT_SCOPE)
  endif()
endfunction()

if(THMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(THMC_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(THMC_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(THMC_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

# ---- install + package config: find_package(thmc) gives thmc::thmc -------------------------------
if(THMC_INSTALL)
  include(CMakePackageConfigHelpers)
  set(THMC_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/thmc)  # arch-independent: header-only
  install(TARGETS thmc thmc_no_fp_contract EXPORT thmcTargets)
  install(DIRECTORY include/thmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT thmcTargets NAMESPACE thmc:: DESTINATION ${THMC_CMAKE_DIR})
  configure_package_config_file(cmake/thmcConfig.cmake.in ${PROJECT_BINARY_DIR}/thmcConfig.cmake
    INSTALL_DESTINATION ${THMC_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/thmcConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/thmcConfig.cmake ${PROJECT_BINARY_DIR}/thmcConfigVersion.cmake
    DESTINATION ${THMC_CMAKE_DIR})
  # pkg-config (arch-independent, share/pkgconfig), relocatable through ${pcfiledir}.
  if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
    message(FATAL_ERROR "thmc: the pkg-config file needs relative CMAKE_INSTALL_INCLUDEDIR and CMAKE_INSTALL_DATADIR")
  endif()
  file(RELATIVE_PATH THMC_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_DATADIR}/pkgconfig /prefix)
  configure_file(cmake/thmc.pc.in ${PROJECT_BINARY_DIR}/thmc.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/thmc.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
endif()
