thmc_optional_package(_thmc_have_gtest GTest "the tests" libgtest-dev)
if(NOT _thmc_have_gtest)
  return()
endif()
# independent linear algebra for reference checks
thmc_optional_package(_thmc_have_eigen Eigen3 "the Eigen reference tests" libeigen3-dev 3.3 NO_MODULE)
# The tests that include Eigen (directly or through thmc/eigen.hpp); only these link it.
set(THMC_EIGEN_TESTS thmc_contact_timestep_eigen_test thmc_math_eigen_test thmc_bond_spin_floquet_test)
include(GoogleTest)

# One executable per test source: tests/<group>/<name>_test.cpp -> thmc_<group>_<name>_test.
file(GLOB_RECURSE THMC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER THMC_TEST_SOURCES EXCLUDE REGEX "/consumer/")
foreach(source IN LISTS THMC_TEST_SOURCES)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cpp$" "" name ${rel})
  string(REPLACE "/" "_" name "thmc_${name}")
  if(name IN_LIST THMC_EIGEN_TESTS AND NOT _thmc_have_eigen)
    continue()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE thmc::thmc thmc_project_options GTest::gtest_main)
  if(name IN_LIST THMC_EIGEN_TESTS)
    target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # the project's notes, for tests that check a table of the docs against the library's
  target_compile_definitions(${name} PRIVATE THMC_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endforeach()

# Two translation units including every public header, linked together: catches a missing `inline`.
add_executable(thmc_odr_test odr/odr_a.cpp odr/odr_b.cpp)
target_link_libraries(thmc_odr_test PRIVATE thmc::thmc thmc_project_options GTest::gtest_main)
gtest_discover_tests(thmc_odr_test DISCOVERY_MODE PRE_TEST)

# Consumer projects: one through find_package on an installed tree, one through add_subdirectory.
if(THMC_INSTALL)
  set(prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix)
  add_test(NAME consumer_install
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
  set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP thmc_installed)
  add_test(NAME consumer_find_package
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
      ${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package ${CMAKE_CURRENT_BINARY_DIR}/consumer/find_package
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      --test-command thmc_consumer)
  set_tests_properties(consumer_find_package PROPERTIES FIXTURES_REQUIRED thmc_installed)
endif()
add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/consumer/add_subdirectory
    ${CMAKE_CURRENT_BINARY_DIR}/consumer/add_subdirectory
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DTHMC_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    --test-command thmc_consumer)

# A configure with only a compiler and CMake: every package a part needs hidden from find_package.
# It must succeed (the parts that need them skipped, one line each), install the library, and a
# find_package consumer must build against that install.
if(THMC_INSTALL)
  set(_bare ${CMAKE_CURRENT_BINARY_DIR}/consumer/bare)
  set(_hidden)
  foreach(package GTest Eigen3 benchmark nlohmann_json LAMMPS Python pybind11)
    list(APPEND _hidden -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
  endforeach()
  add_test(NAME consumer_configure_bare
           COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${_bare}/build -G ${CMAKE_GENERATOR}
                   -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DTHMC_BUILD_EXAMPLES=ON -DTHMC_BUILD_BENCHMARKS=OFF
                   -DTHMC_CUDA_CHECK=OFF ${_hidden})
  set_tests_properties(consumer_configure_bare PROPERTIES FIXTURES_SETUP thmc_bare_configured
    PASS_REGULAR_EXPRESSION "thmc: the tests skipped: GTest not found .Debian: libgtest-dev.")
  add_test(NAME consumer_install_bare COMMAND ${CMAKE_COMMAND} --install ${_bare}/build --prefix ${_bare}/prefix)
  set_tests_properties(consumer_install_bare PROPERTIES FIXTURES_REQUIRED thmc_bare_configured
                       FIXTURES_SETUP thmc_bare_installed)
  add_test(NAME consumer_find_package_bare
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
      ${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package ${_bare}/consumer
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_PREFIX_PATH=${_bare}/prefix -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} ${_hidden}
      --test-command thmc_consumer)
  set_tests_properties(consumer_find_package_bare PROPERTIES FIXTURES_REQUIRED thmc_bare_installed)
  # The same install through its pkg-config file: compiled with the flags pkg-config gives, and run.
  find_program(THMC_PKG_CONFIG NAMES pkg-config pkgconf)
  if(THMC_PKG_CONFIG)
    add_test(NAME consumer_pkg_config_bare
      COMMAND ${CMAKE_COMMAND} -DPKG_CONFIG=${THMC_PKG_CONFIG} -DPREFIX=${_bare}/prefix
              -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer.cpp
              -DOUT=${_bare}/pkg_config_consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/pkg_config.cmake)
    set_tests_properties(consumer_pkg_config_bare PROPERTIES FIXTURES_REQUIRED thmc_bare_installed)
  else()
    message(STATUS "thmc: consumer_pkg_config_bare skipped: pkg-config not found (Debian: pkgconf)")
  endif()
endif()

# The kernels as CUDA device code: compiled by nvcc when one is found (built, not run; no GPU needed).
option(THMC_CUDA_CHECK "Compile the device-code check with nvcc when available" ON)
if(THMC_CUDA_CHECK AND NOT THMC_SANITIZE)
  if(NOT DEFINED CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX} AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
endif()
if(THMC_CUDA_CHECK AND NOT THMC_SANITIZE AND CMAKE_CUDA_COMPILER)
  enable_language(CUDA)
  add_library(thmc_cuda_device_check OBJECT cuda/device_kernels.cu)
  target_link_libraries(thmc_cuda_device_check PRIVATE thmc::thmc)
  set_target_properties(thmc_cuda_device_check PROPERTIES CUDA_STANDARD 17 CUDA_ARCHITECTURES 90
                        EXCLUDE_FROM_ALL ON)
  # std::numeric_limits members are constexpr host functions: nvcc needs --expt-relaxed-constexpr.
  target_compile_options(thmc_cuda_device_check PRIVATE --expt-relaxed-constexpr -Werror all-warnings)
  add_test(NAME cuda_device_code_builds
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target thmc_cuda_device_check)
else()
  message(STATUS "thmc: nvcc not found (or sanitizer build): CUDA device-code check skipped")
endif()

# Invalid compile-time configurations must fail to build with a readable message.
foreach(case environment_without_bond integer_real part_without_state damping_without_masses
             batcher_temporary_parameters criterion_int_codes)
  add_executable(thmc_compile_fail_${case} EXCLUDE_FROM_ALL compile_fail/${case}.cpp)
  target_link_libraries(thmc_compile_fail_${case} PRIVATE thmc::thmc)
  add_test(NAME compile_fail_${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target thmc_compile_fail_${case})
endforeach()
set_tests_properties(compile_fail_environment_without_bond PROPERTIES
  PASS_REGULAR_EXPRESSION "feature::environment_updates needs feature::bond")
set_tests_properties(compile_fail_integer_real PROPERTIES
  PASS_REGULAR_EXPRESSION "Real must be a floating-point type")
set_tests_properties(compile_fail_part_without_state PROPERTIES
  PASS_REGULAR_EXPRESSION "the particle part needs `template <class L> using StateOf`")
set_tests_properties(compile_fail_damping_without_masses PROPERTIES
  PASS_REGULAR_EXPRESSION "a law with damping needs the masses")
set_tests_properties(compile_fail_batcher_temporary_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "use of deleted function")
set_tests_properties(compile_fail_criterion_int_codes PROPERTIES
  PASS_REGULAR_EXPRESSION "declare them `enum class ... : thmc::Code`")
