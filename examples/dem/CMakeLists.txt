# The reference DEM: a small sphere DEM that uses thmc exactly as a host code does.
# summary.json (ordered_json: keys in written order)
thmc_optional_package(_thmc_have_json nlohmann_json "the reference DEM" nlohmann-json3-dev 3.9)
if(NOT _thmc_have_json)
  return()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(thmc_dem_core STATIC ${THMC_DEM_CORE_SOURCES})
target_include_directories(thmc_dem_core PUBLIC src)
target_link_libraries(thmc_dem_core PUBLIC thmc::thmc PRIVATE thmc_project_options nlohmann_json::nlohmann_json)
target_compile_features(thmc_dem_core PUBLIC cxx_std_17)
# The DEM is built and run on the same machine: tuning for it is worth ~1.5x (AVX2/FMA in the kernel).
option(THMC_DEM_NATIVE "Build the reference DEM with -march=native" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native THMC_DEM_HAS_MARCH_NATIVE)
# No contraction into FMA: a fused a*b+c rounds differently depending on where the compiler
# inlines the kernel, and the host's forces must equal the library's to the bit.
if(THMC_DEM_NATIVE AND THMC_DEM_HAS_MARCH_NATIVE)
  target_compile_options(thmc_dem_core PUBLIC -march=native -ffp-contract=off)
endif()

# Beyond the paper: bonds outside the stability field dissociate at a finite rate (docs/physics.md 14).
option(THMC_DEM_DISSOCIATION "Reference DEM: hydrate outside the stability field dissociates (Kim-Bishnoi)" OFF)
if(THMC_DEM_DISSOCIATION)
  target_compile_definitions(thmc_dem_core PUBLIC THMC_DEM_DISSOCIATION=1)
endif()

add_executable(thmc_dem src/main.cpp)
target_link_libraries(thmc_dem PRIVATE thmc_dem_core thmc_project_options)

# Calibration of one scene parameter against target metrics (calibrate.py drives it).
add_library(thmc_dem_calibration STATIC src/calibrate.cpp)
target_link_libraries(thmc_dem_calibration PUBLIC thmc_dem_core PRIVATE thmc_project_options nlohmann_json::nlohmann_json)
add_executable(thmc_dem_calibrate src/calibrate_main.cpp)
target_link_libraries(thmc_dem_calibrate PRIVATE thmc_dem_calibration thmc_project_options)

if(THMC_BUILD_TESTS)
  thmc_optional_package(_thmc_have_gtest GTest "the reference DEM's tests" libgtest-dev)
endif()
if(THMC_BUILD_TESTS AND _thmc_have_gtest)
  include(GoogleTest)
  add_executable(thmc_dem_test tests/dem_test.cpp)
  target_link_libraries(thmc_dem_test PRIVATE thmc_dem_core thmc_project_options GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  gtest_discover_tests(thmc_dem_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dem)
  # Calibration (recovers alpha_s = 30 from the DEM's own yields, ~1 min) and the size-effect keys.
  add_executable(thmc_dem_calibrate_test tests/calibrate_test.cpp tests/size_effect_test.cpp)
  target_link_libraries(thmc_dem_calibrate_test PRIVATE thmc_dem_calibration thmc_project_options GTest::gtest_main)
  target_compile_definitions(thmc_dem_calibrate_test PRIVATE THMC_DEM_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
  gtest_discover_tests(thmc_dem_calibrate_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dem)
  # Environment paths (test = env): a bonded pair under load, a sample held at constant stress.
  add_executable(thmc_dem_environment_test tests/environment_test.cpp)
  target_link_libraries(thmc_dem_environment_test PRIVATE thmc_dem_core thmc_project_options GTest::gtest_main)
  gtest_discover_tests(thmc_dem_environment_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dem)
  # Checkpoints under faults: damaged files, failed writes, killed processes (runs thmc_dem itself).
  add_executable(thmc_dem_checkpoint_test tests/checkpoint_test.cpp)
  target_link_libraries(thmc_dem_checkpoint_test PRIVATE thmc_dem_core thmc_project_options GTest::gtest_main)
  target_compile_definitions(thmc_dem_checkpoint_test PRIVATE THMC_DEM_EXE="$<TARGET_FILE:thmc_dem>")
  add_dependencies(thmc_dem_checkpoint_test thmc_dem)
  # Its sample, prepared once for the tests' processes (the keys of the test's fixture).
  set(_checkpoint_sample ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_sample)
  add_test(NAME thmc_dem_checkpoint_sample
           COMMAND thmc_dem test=prepare sample.particles=300 sample.prepare_strain_rate=200 load.log_stress_rate=3000
                   hydrate.normalisation=geometric output.progress_interval=0 hydrate.salinity=10
                   load.final_stress=4e6 output.dir=${_checkpoint_sample})
  set_tests_properties(thmc_dem_checkpoint_sample PROPERTIES LABELS dem FIXTURES_SETUP dem_checkpoint_sample)
  gtest_discover_tests(thmc_dem_checkpoint_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dem FIXTURES_REQUIRED dem_checkpoint_sample
                                  ENVIRONMENT THMC_DEM_CHECKPOINT_SAMPLE=${_checkpoint_sample}/sample.bin)
  # The command line fails fast, naming the key.
  add_test(NAME thmc_dem_cli_unknown_key COMMAND thmc_dem sample.partcles=10)
  set_tests_properties(thmc_dem_cli_unknown_key PROPERTIES LABELS dem
                       PASS_REGULAR_EXPRESSION "unknown key 'sample.partcles' .did you mean 'sample.particles'.")
  add_test(NAME thmc_dem_cli_missing_file COMMAND thmc_dem --config ${CMAKE_CURRENT_BINARY_DIR}/no_such.cfg)
  set_tests_properties(thmc_dem_cli_missing_file PROPERTIES LABELS dem
                       PASS_REGULAR_EXPRESSION "cannot read '[^']*no_such.cfg': No such file or directory")
  # Exit status: 2 for a refused key or value, 3 for a run that numerics.max_steps stopped.
  add_test(NAME thmc_dem_cli_exit_status
           COMMAND sh -c "$<TARGET_FILE:thmc_dem> sample.mean_radius=-1e-4 2>/dev/null; test $? -eq 2 || exit 1; \
$<TARGET_FILE:thmc_dem> sample.particles=12 numerics.max_steps=20 output.progress_interval=0 \
output.dir=${CMAKE_CURRENT_BINARY_DIR}/exit_status >/dev/null 2>&1; test $? -eq 3")
  set_tests_properties(thmc_dem_cli_exit_status PROPERTIES LABELS dem)
  add_test(NAME thmc_dem_cli_negative_size COMMAND thmc_dem sample.mean_radius=-1e-4)
  set_tests_properties(thmc_dem_cli_negative_size PROPERTIES LABELS dem
                       PASS_REGULAR_EXPRESSION "key 'sample.mean_radius' = '-1e-4' m: must be > 0")
  add_test(NAME thmc_dem_cli_impossible_saturation COMMAND thmc_dem hydrate.saturation=1.5)
  set_tests_properties(thmc_dem_cli_impossible_saturation PROPERTIES LABELS dem
                       PASS_REGULAR_EXPRESSION "key 'hydrate.saturation' = '1.5': must be > 0 and <= 1")
  # The paper's results, written once in docs/physics.md section 9, as the report scripts read them.
  find_program(_thmc_python3 NAMES python3)
  if(_thmc_python3)
    add_test(NAME thmc_dem_paper_targets COMMAND ${_thmc_python3} ${CMAKE_CURRENT_SOURCE_DIR}/paper_targets.py)
    set_tests_properties(thmc_dem_paper_targets PROPERTIES LABELS dem
                         PASS_REGULAR_EXPRESSION "paper targets read from")
  endif()
  # The VTK output (XML PolyData, .pvd series) read back by VTK's own reader (Debian's python3-vtk9).
  set(_thmc_vtk_python /usr/bin/python3)
  execute_process(COMMAND ${_thmc_vtk_python} -c "import vtk" RESULT_VARIABLE _thmc_no_vtk OUTPUT_QUIET ERROR_QUIET)
  if(_thmc_no_vtk EQUAL 0)
    set(_vtk_out ${CMAKE_CURRENT_BINARY_DIR}/vtk_read_back)
    add_test(NAME thmc_dem_vtk_read_back
             COMMAND sh -c "rm -rf ${_vtk_out} && $<TARGET_FILE:thmc_dem> sample.particles=100 load.final_stress=2e6 \
hydrate.salinity=10 output.vtk_interval=5000 output.progress_interval=0 output.dir=${_vtk_out} >/dev/null && \
${_thmc_vtk_python} ${CMAKE_CURRENT_SOURCE_DIR}/tests/vtk_read_back.py ${_vtk_out}")
    set_tests_properties(thmc_dem_vtk_read_back PROPERTIES LABELS dem PASS_REGULAR_EXPRESSION "read by VTK")
  elseif(THMC_REQUIRE_ALL)
    message(FATAL_ERROR "thmc: the VTK read-back test needs VTK's Python module (Debian: python3-vtk9)")
  else()
    message(STATUS "thmc: the VTK read-back test skipped: no VTK Python module (Debian: python3-vtk9)")
  endif()
endif()
