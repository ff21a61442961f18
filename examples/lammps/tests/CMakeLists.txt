# Tests of the LAMMPS adapter (ctest). The decks are in ../inputs; each run writes its table under
# the build tree; compare_tables checks them.
find_package(GTest REQUIRED)

# Where LAMMPS has PLUGIN the tests run the plugin: LAMMPS's own lmp with `plugin load thmc.so`
# (every test name then holds "plugin"); otherwise thmc_lmp, the driver with the styles built in.
if(THMC_LAMMPS_HAS_PLUGIN)
  set(_t thmc_lammps_plugin_)
  set(_lmp ${THMC_LAMMPS_EXECUTABLE})
  set(_lmp_args -var plugin $<TARGET_FILE:thmc_plugin>)
else()
  set(_t thmc_lammps_)
  set(_lmp $<TARGET_FILE:thmc_lmp>)
  set(_lmp_args)
endif()

# 1. A bonded pair under prescribed motion: LAMMPS forces and torques = the library's, to 1e-12
#    (through the library interface of LAMMPS: the test creates the instance and loads the styles).
#    With `normalisation published` (bonded_pair, environment_updates), `exact`, and no keyword (the
#    library is then driven with geometric: the pair's default must be geometric); each case also
#    checks that the library with another reading differs from the pair, so the reading is seen.
if(THMC_LAMMPS_HAS_PLUGIN)
  add_executable(thmc_lammps_bonded_pair_test bonded_pair_test.cpp)
  target_include_directories(thmc_lammps_bonded_pair_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  target_include_directories(thmc_lammps_bonded_pair_test SYSTEM PRIVATE ${THMC_LAMMPS_SOURCE_DIR} ${_lammps_inc})
  target_compile_definitions(thmc_lammps_bonded_pair_test PRIVATE
                             THMC_LAMMPS_VERSION_NUMBER=${THMC_LAMMPS_VERSION_NUMBER}
                             THMC_TEST_PLUGIN="$<TARGET_FILE:thmc_plugin>")
  target_link_libraries(thmc_lammps_bonded_pair_test PRIVATE thmc::thmc LAMMPS::lammps GTest::gtest)
  add_dependencies(thmc_lammps_bonded_pair_test thmc_plugin)
  add_test(NAME ${_t}bonded_pair
           COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPair.ForcesAndTorquesEqualTheLibrary)
  add_test(NAME ${_t}environment_updates
           COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPair.PerAtomEnvironmentFollowedByTheBond)
  add_test(NAME ${_t}energy
           COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPair.EnergiesEqualTheLibrary)
  set_tests_properties(${_t}bonded_pair ${_t}environment_updates ${_t}energy
                       PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
else()
  add_executable(thmc_lammps_bonded_pair_test bonded_pair_test.cpp)
  target_link_libraries(thmc_lammps_bonded_pair_test PRIVATE thmc_lammps_styles GTest::gtest)
  add_test(NAME thmc_lammps_bonded_pair COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPair.*)
  set_tests_properties(thmc_lammps_bonded_pair PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME ${_t}normalisation_exact
         COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPairNormalisation.ExactEqualsTheLibraryWithExact)
add_test(NAME ${_t}normalisation_default_geometric
         COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPairNormalisation.DefaultIsGeometric)
add_test(NAME ${_t}size_effect
         COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPairSizeEffect.*)
# Portable contact states (thmc/states): written as text mid-run, read into a fresh LAMMPS, the same
# forces at every step after; the library reading the file gives the pair's next step.
add_test(NAME ${_t}states_text_continue
         COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsBondedPairStates.*)
set_tests_properties(${_t}normalisation_exact ${_t}normalisation_default_geometric ${_t}size_effect
                     ${_t}states_text_continue PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
target_compile_options(thmc_lammps_bonded_pair_test PRIVATE ${_thmc_lammps_warnings})

# The reference DEM (examples/dem) as the other host of the portable contact states: a bonded pair
# goes LAMMPS -> file -> DEM -> file -> LAMMPS (LammpsDemRoundTrip), built where the DEM's sources
# and nlohmann-json are here; otherwise a test says why it is skipped.
set(_dem ${CMAKE_CURRENT_SOURCE_DIR}/../../dem)
find_package(nlohmann_json 3.9 QUIET)
if(EXISTS ${_dem}/sources.cmake AND nlohmann_json_FOUND)
  include(${_dem}/sources.cmake)
  list(TRANSFORM THMC_DEM_CORE_SOURCES PREPEND ${_dem}/)
  add_library(thmc_lammps_dem STATIC ${THMC_DEM_CORE_SOURCES})
  target_include_directories(thmc_lammps_dem PUBLIC ${_dem}/src)
  target_link_libraries(thmc_lammps_dem PUBLIC thmc::thmc PRIVATE nlohmann_json::nlohmann_json)
  target_compile_features(thmc_lammps_dem PUBLIC cxx_std_17)
  target_link_libraries(thmc_lammps_bonded_pair_test PRIVATE thmc_lammps_dem)
  target_compile_definitions(thmc_lammps_bonded_pair_test PRIVATE THMC_TEST_DEM=1)
  add_test(NAME ${_t}states_dem_round_trip COMMAND thmc_lammps_bonded_pair_test --gtest_filter=LammpsDemRoundTrip.*)
  set_tests_properties(${_t}states_dem_round_trip PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
else()
  add_test(NAME ${_t}states_dem_round_trip
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: the reference DEM's sources (${_dem}) or nlohmann-json (nlohmann-json3-dev) not found")
  set_tests_properties(${_t}states_dem_round_trip PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

add_executable(thmc_lammps_compare_tables compare_tables.cpp)
target_compile_options(thmc_lammps_compare_tables PRIVATE ${_thmc_lammps_warnings})
target_compile_features(thmc_lammps_compare_tables PRIVATE cxx_std_17)

set(_deck ${CMAKE_CURRENT_SOURCE_DIR}/../inputs/in.cemented_sample.lmp)
set(_replay_deck ${CMAKE_CURRENT_SOURCE_DIR}/in.replay.lmp)  # two touching grains (tests 2g', 2j)
set(_runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
file(MAKE_DIRECTORY ${_runs})
set(_steps 3000)
set(_split 1500)
# Columns that are counts (intact, broken, broken by mode, contacts, coordination): equal, not close.
set(_counts 2,3,4,5,6,7,8,9,10,11,12,13,14)
# Open MPI as root and with more ranks than cores (harmless for other MPIs).
set(_mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
if(THMC_SANITIZE)
  list(APPEND _mpi_env ASAN_OPTIONS=detect_leaks=0)  # Open MPI's own allocations at exit
endif()

# run_sample(NAME NP [VAR VALUE ...]): the sample deck on NP ranks, output runs/NAME.txt, restart
# file runs/${_restart} (sample.restart unless the caller sets _restart).
set(_restart sample.restart)
function(run_sample name np)
  set(args -in ${_deck} -log ${_runs}/${name}.log -screen none -var steps ${_steps} -var split ${_split}
           -var out ${_runs}/${name}.txt -var csv ${_runs}/${name}.csv -var restart ${_runs}/${_restart}
           ${_lmp_args} ${ARGN})
  if(np EQUAL 1)
    add_test(NAME ${_t}run_${name} COMMAND ${_lmp} ${args})
    set_tests_properties(${_t}run_${name} PROPERTIES ENVIRONMENT "${_mpi_env}")
  else()
    add_test(NAME ${_t}run_${name}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
                     ${_lmp} ${MPIEXEC_POSTFLAGS} ${args})
    set_tests_properties(${_t}run_${name} PROPERTIES ENVIRONMENT "${_mpi_env}" PROCESSORS ${np})
  endif()
  set_tests_properties(${_t}run_${name} PROPERTIES FIXTURES_SETUP ${name})
endfunction()

# compare(NAME A B RTOL [FIRST_STEP]): tables A and B agree (counts exactly).
function(compare name a b rtol)
  add_test(NAME ${_t}${name}
           COMMAND thmc_lammps_compare_tables ${_runs}/${a}.txt ${_runs}/${b}.txt ${rtol} ${_counts} ${ARGN})
  set_tests_properties(${_t}${name} PROPERTIES FIXTURES_REQUIRED "${a};${b}")
endfunction()

# 2. Restart mid-run: reading the restart and running on gives the same table, to the bit, as the
#    second run of the same process; and it continues the uninterrupted run (which differs only by
#    the force re-evaluation at the start of any run in a deforming box, which the bonds' normal
#    springs feel through the positions: 1.4e-4 of the diagonal stress columns here, 1.3e-3 of the
#    off-diagonal yz column, whose largest value is about 0.1 % of the largest diagonal one).
run_sample(full 1)
run_sample(split 1 -var mode split)
run_sample(first 1 -var mode first -var states_out ${_runs}/sample.states)
set_tests_properties(${_t}run_first PROPERTIES FIXTURES_SETUP "first;restart_file")
run_sample(second 1 -var mode second)
set_tests_properties(${_t}run_second PROPERTIES FIXTURES_REQUIRED restart_file)
math(EXPR _after "${_split} + 1")
compare(restart_continues_run split second 0 ${_after})
compare(restart_continues_uninterrupted full second 3e-3 ${_after})

# restart_carries(TAG SETTING WRITE OVERRIDE): a restart written with the pair_style arguments WRITE
# (given as -var assignments, with update 100: every intact bond takes the hydrate properties of its
# environment every 100 steps, so the setting in force after the restart shows in the table)
# continues with them: the same table, to the bit, as the second run of one process
# (restart_keeps_SETTING). OVERRIDE after read_restart changes the setting, and that differs
# (restart_SETTING_matters: compare_tables must report differences, or the first comparison would
# not see the setting).
function(restart_carries tag setting write override)
  set(_restart ${tag}.restart)
  run_sample(split_${tag} 1 -var mode split ${write} -var update 100)
  run_sample(first_${tag} 1 -var mode first ${write} -var update 100)
  set_tests_properties(${_t}run_first_${tag} PROPERTIES FIXTURES_SETUP "first_${tag};${tag}_restart_file")
  run_sample(second_${tag} 1 -var mode second)
  run_sample(second_${tag}_overridden 1 -var mode second ${override})
  set_tests_properties(${_t}run_second_${tag} ${_t}run_second_${tag}_overridden PROPERTIES
                       FIXTURES_REQUIRED ${tag}_restart_file)
  compare(restart_keeps_${setting} split_${tag} second_${tag} 0 ${_after})
  add_test(NAME ${_t}restart_${setting}_matters
           COMMAND thmc_lammps_compare_tables ${_runs}/second_${tag}.txt ${_runs}/second_${tag}_overridden.txt 0
                   ${_counts} ${_after})
  set_tests_properties(${_t}restart_${setting}_matters PROPERTIES
                       FIXTURES_REQUIRED "second_${tag};second_${tag}_overridden"
                       PASS_REGULAR_EXPRESSION "compare_tables: step [0-9]+ column [0-9]+: ")
endfunction()

# 2a. The reading of L across a restart: written with `normalisation exact`, overridden by
#     `pair_style thmc normalisation published`.
restart_carries(exact normalisation "-var;normalisation;exact" "-var;restart_normalisation;published")
# 2a'. The size effect across a restart: written with `size_effect constant 3`, overridden by
#     `pair_style thmc size_effect constant 30`.
restart_carries(size3 size_effect "-var;size_effect;constant 3" "-var;restart_size_effect;constant 30")

# 2d. The restart with `normalisation geometric` (pair thmc's default reading: bonds about 9x weaker
#     than published, 250 of the 1301 break, most in a cascade from step 1850 to 2200), written at
#     step 2000, inside the cascade and in a step where a bond breaks (broken 82 -> 83): reading it
#     and running on gives the same table, to the bit, as the second run of one process, every 10
#     steps (counts, broken bonds by mode, stresses). There is no geometric comparison against the
#     uninterrupted run: a new run starts from forces evaluated in the box of the end of its first
#     step and with full-step velocities (LAMMPS's run setup, the same with gran/hooke/history),
#     1e-6..1e-4 of the stresses one step later, and in the cascade that decides a bond (README,
#     Restarts).
set(_restart geometric.restart)
set(_split 2000)
run_sample(split_geometric 1 -var mode split -var normalisation geometric -var every 10)
run_sample(first_geometric 1 -var mode first -var normalisation geometric -var every 10)
set_tests_properties(${_t}run_first_geometric PROPERTIES FIXTURES_SETUP "first_geometric;geometric_restart_file")
run_sample(second_geometric 1 -var mode second -var every 10)
set_tests_properties(${_t}run_second_geometric PROPERTIES FIXTURES_REQUIRED geometric_restart_file)
compare(restart_continues_run_geometric split_geometric second_geometric 0 2001)
set(_restart sample.restart)
set(_split 1500)

# 2c. A reading that pair_style thmc does not know is refused, naming it and the accepted ones.
add_test(NAME ${_t}refuses_normalisation
         COMMAND ${_lmp} -in ${_deck} -log none -var normalisation Published -var steps 10
                 -var out ${_runs}/refused_normalisation.txt -var csv ${_runs}/refused_normalisation.csv ${_lmp_args})
set_tests_properties(${_t}refuses_normalisation PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: pair_style thmc: normalisation Published: expected published, exact or geometric")

# 2b. pair_style thmc kernel scalar (pair by pair) against the default kernel batch (W pairs at a
#     time through thmc::batch::PairBatcher): the same table to the bit (the adapter compiles without
#     floating-point contraction), bond breakage included.
run_sample(full_scalar 1 -var kernel scalar)
compare(kernel_batch_equals_scalar full full_scalar 0)

# 2g'. pair_style thmc storage float (each contact's history packed, thmc::CompactState: reals as
#     floats but the gap): the same counts, and stresses within 1e-4 of storage double, relative to
#     each column's largest value (measured on this sample: bond and grain virial diagonals 3e-8 to
#     5e-8, off-diagonals up to 3e-6, the small yz stress 1.8e-5); batch == scalar to the bit; a
#     restart keeps the storage (the same table, to the bit, as the second run of one process), and
#     a storage the restart's history was not written with is refused; 1 vs 2 ranks below.
run_sample(full_float 1 -var storage float)
compare(storage_float_near_double full full_float 1e-4)
run_sample(full_float_scalar 1 -var storage float -var kernel scalar)
compare(storage_float_batch_equals_scalar full_float full_float_scalar 0)
set(_restart float.restart)
run_sample(split_float 1 -var mode split -var storage float)
run_sample(first_float 1 -var mode first -var storage float)
set_tests_properties(${_t}run_first_float PROPERTIES FIXTURES_SETUP "first_float;float_restart_file")
run_sample(second_float 1 -var mode second)
set_tests_properties(${_t}run_second_float PROPERTIES FIXTURES_REQUIRED float_restart_file)
compare(restart_keeps_storage split_float second_float 0 ${_after})
add_test(NAME ${_t}refuses_restart_storage_change
         COMMAND ${_lmp} -in ${_deck} -log none -var mode second -var steps ${_steps} -var split ${_split}
                 -var restart ${_runs}/float.restart -var restart_storage double
                 -var out ${_runs}/refused_storage.txt -var csv ${_runs}/refused_storage.csv ${_lmp_args})
set_tests_properties(${_t}refuses_restart_storage_change PROPERTIES FIXTURES_REQUIRED float_restart_file
                     ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "per-contact history .fix neigh/history. of [0-9]+ values per contact, this pair stores [0-9]+ .its contact state with its storage setting.")
set(_restart sample.restart)
add_test(NAME ${_t}refuses_storage_change_between_runs
         COMMAND ${_lmp} -in ${_replay_deck} -log none -var storage_then float ${_lmp_args})
set_tests_properties(${_t}refuses_storage_change_between_runs PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: pair thmc: storage float keeps [0-9]+ doubles of history per contact, this simulation's history has [0-9]+: storage cannot change once pair thmc has run")

# 2d. Input a user cannot mean: another unit style, a temperature in degrees C, a pressure in MPa.
add_test(NAME ${_t}refuses_units_metal
         COMMAND ${_lmp} -in ${_deck} -log none -var units metal -var steps 10
                 -var out ${_runs}/refused_units.txt -var csv ${_runs}/refused_units.csv ${_lmp_args})
add_test(NAME ${_t}refuses_celsius
         COMMAND ${_lmp} -in ${_deck} -log none -var environment "5.0 10.0e6 3.0" -var steps 10
                 -var out ${_runs}/refused_celsius.txt -var csv ${_runs}/refused_celsius.csv ${_lmp_args})
add_test(NAME ${_t}refuses_megapascal
         COMMAND ${_lmp} -in ${_deck} -log none -var environment "278.0 10 3.0" -var steps 10
                 -var out ${_runs}/refused_mpa.txt -var csv ${_runs}/refused_mpa.csv ${_lmp_args})
set_tests_properties(${_t}refuses_units_metal PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: pair thmc needs units si .the thmc law is in SI: m, kg, s, N, Pa, K.; this input has units metal")
set_tests_properties(${_t}refuses_celsius PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: pair_style thmc environment: T = 5.0 K: must be >= 100 K: far colder than any condition of the model; a temperature in degrees C or F")
set_tests_properties(${_t}refuses_megapascal PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: pair_style thmc environment: P = 10 Pa: must be >= 1000 Pa: below any hydrate's stability .2.2 MPa at 273 K.; a pressure in MPa or bar")

# 2f. size_effect: a value no size effect can have, a kind the library does not know, and a
#     Weibull size effect with environment updates (a bond's volume is not kept) are refused.
foreach(case "weibull_update|weibull 5.4647173|10|ERROR: pair thmc: size_effect weibull needs update 0: a bond's alpha_s comes from its volume at formation"
             "negative_alpha|constant -3|0|ERROR: pair_style thmc size_effect: thmc: invalid size_effect.alpha = -3 .must be > 0."
             "unknown_kind|exponential 3|0|ERROR: pair_style thmc: size_effect exponential: expected constant or weibull")
  string(REPLACE "|" ";" _parts "${case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _effect)
  list(GET _parts 2 _update)
  list(GET _parts 3 _message)
  add_test(NAME ${_t}refuses_size_effect_${_name}
           COMMAND ${_lmp} -in ${_deck} -log none -var size_effect "${_effect}" -var update ${_update} -var steps 10
                   -var out ${_runs}/refused_${_name}.txt -var csv ${_runs}/refused_${_name}.csv ${_lmp_args})
  set_tests_properties(${_t}refuses_size_effect_${_name} PROPERTIES ENVIRONMENT "${_mpi_env}"
                       PASS_REGULAR_EXPRESSION "${_message}")
endforeach()

# 2g. A pair_coeff name without its group (the library names it particle.friction) is refused with
#     the closest name.
add_test(NAME ${_t}refuses_unqualified_coefficient
         COMMAND ${_lmp} -in ${_deck} -log none -var friction "friction 0.5" -var steps 10
                 -var out ${_runs}/refused_coefficient.txt -var csv ${_runs}/refused_coefficient.csv ${_lmp_args})
set_tests_properties(${_t}refuses_unqualified_coefficient PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: pair_coeff thmc: thmc: unknown parameter 'friction' .did you mean 'particle.friction'..")

# 2i. thmc/states refuses a file it cannot use, naming why: a contact whose atoms are no longer a
#     listed pair, states of another composition (the file's header names it), a missing file.
set(_states_deck ${CMAKE_CURRENT_SOURCE_DIR}/in.states.lmp)
file(WRITE ${_runs}/states_full.txt "# thmc contact states\nformat 1\nthmc 0.1.0\ncomposition full\ncontacts 0\ncolumns id_i id_j\n")
function(states_refused tag regex)  # ARGN: the deck's variables
  add_test(NAME ${_t}states_refuses_${tag} COMMAND ${_lmp} -in ${_states_deck} -log none ${ARGN} ${_lmp_args})
  set_tests_properties(${_t}states_refuses_${tag} PROPERTIES ENVIRONMENT "${_mpi_env}"
                       PASS_REGULAR_EXPRESSION "ERROR: thmc/states read: ${regex}")
endfunction()
states_refused(unlisted_contact "1 of the 1 contacts of '[^']*states_moved.txt' are not listed pairs of this run"
               -var write ${_runs}/states_moved.txt -var move 0.003)
states_refused(other_composition
               "thmc: contact states [^ ]*states_full.txt:4: states of the composition 'full'; this law is 'all'"
               -var write ${_runs}/states_written.txt -var read ${_runs}/states_full.txt)
states_refused(missing_file "cannot read '[^']*no_such_states.txt': No such file or directory"
               -var write ${_runs}/states_written2.txt -var read ${_runs}/no_such_states.txt)

# 2j. thmc/replay (a benchmark command) steps the contacts the last evaluation stepped: one for two
#     touching grains; refused once the atoms have moved (here apart: none to step), and for 0 passes.
add_test(NAME ${_t}replay_steps_the_last_contacts COMMAND ${_lmp} -in ${_replay_deck} -log none ${_lmp_args})
set_tests_properties(${_t}replay_steps_the_last_contacts PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "thmc/replay: 1 contacts, 2 passes: batch [0-9.]+ ns, scalar [0-9.]+ ns per contact"
                     FAIL_REGULAR_EXPRESSION "ERROR")
add_test(NAME ${_t}replay_refuses_moved_atoms COMMAND ${_lmp} -in ${_replay_deck} -log none -var move 0.003 ${_lmp_args})
set_tests_properties(${_t}replay_refuses_moved_atoms PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR on proc 0: thmc/replay: 0 contacts to step now, the last evaluation stepped 1")
add_test(NAME ${_t}replay_refuses_no_passes COMMAND ${_lmp} -in ${_replay_deck} -log none -var passes 0 ${_lmp_args})
set_tests_properties(${_t}replay_refuses_no_passes PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "ERROR: thmc/replay: N = 0 passes: give at least 1")

# 2h. A pair_coeff value is read and checked by the library (thmc::set_parameter): a value with a
#     unit typed after it, and one beyond its unit's physical range (docs/physics.md 17), refused.
function(refused_coefficient tag coefficient regex)
  add_test(NAME ${_t}refuses_coefficient_${tag}
           COMMAND ${_lmp} -in ${_deck} -log none -var friction "${coefficient}" -var steps 10
                   -var out ${_runs}/refused_${tag}.txt -var csv ${_runs}/refused_${tag}.csv ${_lmp_args})
  set_tests_properties(${_t}refuses_coefficient_${tag} PROPERTIES ENVIRONMENT "${_mpi_env}"
                       PASS_REGULAR_EXPRESSION "ERROR: pair_coeff thmc: thmc: invalid ${regex}")
endfunction()
refused_coefficient(text "particle.youngs_modulus 700MPa" "particle.youngs_modulus = '700MPa': not a number: 'MPa' after 700 .give the number alone, in Pa.")
refused_coefficient(beyond_physical_range "particle.youngs_modulus 7e14"
                    "particle.youngs_modulus = 7e.14 Pa .must be at most 1e.13 Pa in magnitude")

# 2e. A possible environment outside the data the correlations were fitted on (docs/physics.md
#     17): answered, with one LAMMPS warning per cause (here the hydrate-ice branch of a saline pore
#     water, 268 K < T0(3 wt%) = 272.15 K), not one per bond or step.
add_test(NAME ${_t}warns_fitted_range
         COMMAND ${_lmp} -in ${_deck} -log none -var environment "268.0 10.0e6 3.0" -var steps 20
                 -var out ${_runs}/fitted_range.txt -var csv ${_runs}/fitted_range.csv ${_lmp_args})
set_tests_properties(${_t}warns_fitted_range PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "WARNING: pair thmc: saline_ice_branch: temperature T below the kink T0.w. of a saline pore water"
                     FAIL_REGULAR_EXPRESSION "ERROR|saline_ice_branch.*saline_ice_branch")

# 3. Restart files that this build cannot continue: the restart of test 2, altered as another build
#    (contact state of another size, feature composition, layout or parameter table), an older pair
#    thmc (no layout record; settings of format 2, before the library's fingerprint) or damage (another history length in fix neigh/history) would write it.
#    LAMMPS must stop with the message that names what differs; the unaltered file runs (test 2).
add_executable(thmc_lammps_alter_restart alter_restart.cpp)
target_compile_options(thmc_lammps_alter_restart PRIVATE ${_thmc_lammps_warnings})
target_compile_features(thmc_lammps_alter_restart PRIVATE cxx_std_17)
set(_refusal_state_doubles
    "ERROR: pair thmc: restart file '[^']*altered_state_doubles.restart': written with thmc [0-9.]+, features rolling.twisting.bond.environment_updates, [0-9]+ doubles of contact state; this build has thmc [0-9.]+, features rolling.twisting.bond.environment_updates, [0-9]+ doubles .storage double. or [0-9]+ .storage float.: its per-contact states cannot be read")
set(_refusal_features
    "ERROR: pair thmc: restart file '[^']*altered_features.restart': written with thmc [0-9.]+, features rolling.twisting.bond, [0-9]+ doubles of contact state; this build has thmc [0-9.]+, features rolling.twisting.bond.environment_updates")
set(_refusal_layout "ERROR: pair thmc: restart file '[^']*altered_layout.restart': contact-state layout 0x[0-9a-f]+ .* differs from this build's 0x[0-9a-f]+")
set(_refusal_coefficients "ERROR: pair thmc: restart file '[^']*altered_coefficients.restart': [0-9]+ pair_coeff parameters per type pair")
set(_refusal_legacy "ERROR: pair thmc: restart file '[^']*altered_legacy.restart': no pair thmc layout record .written by an older pair thmc")
set(_refusal_history
    "ERROR: pair thmc: restart file '[^']*altered_history.restart': per-contact history .fix neigh/history. of [0-9]+ values per contact, this pair stores [0-9]+")
set(_refusal_format2
    "ERROR: pair thmc: restart file '[^']*altered_format2.restart': settings of format 2, written by thmc [0-9.]+ before the contact-state fingerprint of the library and the bond part's own parameters")
foreach(change state_doubles features layout coefficients legacy history format2)
  add_test(NAME ${_t}alter_restart_${change}
           COMMAND thmc_lammps_alter_restart ${_runs}/sample.restart ${_runs}/altered_${change}.restart ${change})
  set_tests_properties(${_t}alter_restart_${change} PROPERTIES FIXTURES_REQUIRED restart_file
                       FIXTURES_SETUP altered_${change})
  add_test(NAME ${_t}refuses_restart_${change}
           COMMAND ${_lmp} -in ${_deck} -log none -var mode second -var steps ${_steps} -var split ${_split}
                   -var restart ${_runs}/altered_${change}.restart -var out ${_runs}/refused_${change}.txt
                   -var csv ${_runs}/refused_${change}.csv ${_lmp_args})
  set_tests_properties(${_t}refuses_restart_${change} PROPERTIES FIXTURES_REQUIRED altered_${change}
                       ENVIRONMENT "${_mpi_env}" PASS_REGULAR_EXPRESSION "${_refusal_${change}}")
endforeach()

# 3a. Restart files of older formats this build reads: format 3 (before the energy budget: no
#     energy fields; read with energy no and no dissipation so far), format 4 (before the
#     size_effect keyword: read with the paper's constant alpha_s) and format 5 (before the storage
#     keyword: read with storage double). Each gives the same table, to the bit, as the unaltered file.
foreach(format format3 format4 format5)
  add_test(NAME ${_t}alter_restart_${format}
           COMMAND thmc_lammps_alter_restart ${_runs}/sample.restart ${_runs}/altered_${format}.restart ${format})
  set_tests_properties(${_t}alter_restart_${format} PROPERTIES FIXTURES_REQUIRED restart_file
                       FIXTURES_SETUP altered_${format})
  set(_restart altered_${format}.restart)
  run_sample(second_${format} 1 -var mode second)
  set(_restart sample.restart)
  set_tests_properties(${_t}run_second_${format} PROPERTIES FIXTURES_REQUIRED altered_${format})
  compare(restart_reads_${format} second second_${format} 0 ${_after})
endforeach()

# 4. The same sample on 1 and 2 MPI ranks: the same broken-bond counts, the same stress history to
#    round-off (and a 1-rank restart file continued on 2 ranks).
if(MPIEXEC_EXECUTABLE)
  run_sample(full_np2 2)
  compare(ranks_1_vs_2 full full_np2 1e-9)
  # With storage float the round-off of another summation order is rounded to float in the
  # history at every step (measured: 2e-8 to 1e-6 of the diagonals, 2.6e-5 of the small yz
  # stress): the bound of storage float against double, counts exact.
  run_sample(full_float_np2 2 -var storage float)
  compare(ranks_1_vs_2_storage_float full_float full_float_np2 1e-4)
  run_sample(second_np2 2 -var mode second)
  set_tests_properties(${_t}run_second_np2 PROPERTIES FIXTURES_REQUIRED restart_file)
  compare(restart_on_2_ranks split second_np2 1e-9 ${_after})
  # Portable states across rank counts: the contact states written as text on 1 rank at the split
  # (run first) and read on 2 over the restart's history: every contact found (a read refuses a
  # contact that is not a listed pair) and the same run to the bit as from the restart alone. The
  # control: the states of a run whose bonds took the other reading of L (normalisation exact, other
  # strengths and stiffnesses) read the same way must change the table, or the first check would
  # not see the file.
  run_sample(second_np2_states 2 -var mode second -var states_in ${_runs}/sample.states)
  set_tests_properties(${_t}run_second_np2_states PROPERTIES FIXTURES_REQUIRED restart_file)
  compare(states_on_2_ranks second_np2 second_np2_states 0 ${_after})
  set(_restart exact_states.restart)
  run_sample(first_exact_states 1 -var mode first -var normalisation exact
             -var states_out ${_runs}/exact.states)
  set(_restart sample.restart)
  run_sample(second_np2_exact_states 2 -var mode second -var states_in ${_runs}/exact.states)
  set_tests_properties(${_t}run_second_np2_exact_states PROPERTIES FIXTURES_REQUIRED "restart_file;first_exact_states")
  add_test(NAME ${_t}states_on_2_ranks_matter
           COMMAND thmc_lammps_compare_tables ${_runs}/second_np2.txt ${_runs}/second_np2_exact_states.txt 0
                   ${_counts} ${_after})
  set_tests_properties(${_t}states_on_2_ranks_matter PROPERTIES
                       FIXTURES_REQUIRED "second_np2;second_np2_exact_states"
                       PASS_REGULAR_EXPRESSION "compare_tables: step [0-9]+ column [0-9]+: ")
else()
  add_test(NAME ${_t}ranks_1_vs_2
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: no mpiexec found (FindMPI): the 2-rank tests need one")
  set_tests_properties(${_t}ranks_1_vs_2 PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

# 5. compute thmc/stress/atom: bond + grain per atom = compute stress/atom's pair part, per atom and
#    column; summed over the atoms = compute pair thmc's bond and grain virial (diagonal); on 1 and
#    2 ranks (ghost halves reverse-communicated).
set(_stress_deck ${CMAKE_CURRENT_SOURCE_DIR}/in.stress_atom.lmp)
add_test(NAME ${_t}stress_atom COMMAND ${_lmp} -in ${_stress_deck} -log none ${_lmp_args})
set_tests_properties(${_t}stress_atom PROPERTIES ENVIRONMENT "${_mpi_env}"
                     PASS_REGULAR_EXPRESSION "thmc/stress/atom: agrees" FAIL_REGULAR_EXPRESSION "ERROR|differs")
if(MPIEXEC_EXECUTABLE)
  add_test(NAME ${_t}stress_atom_np2
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS} ${_lmp} ${MPIEXEC_POSTFLAGS}
                   -in ${_stress_deck} -log none ${_lmp_args})
  set_tests_properties(${_t}stress_atom_np2 PROPERTIES ENVIRONMENT "${_mpi_env}" PROCESSORS 2
                       PASS_REGULAR_EXPRESSION "thmc/stress/atom: agrees" FAIL_REGULAR_EXPRESSION "ERROR|differs")
endif()


# 6. The plugin loads into LAMMPS's own lmp and forms a bond.
if(THMC_LAMMPS_HAS_PLUGIN)
  add_test(NAME thmc_lammps_plugin_load
           COMMAND ${THMC_LAMMPS_EXECUTABLE} -in ${CMAKE_CURRENT_SOURCE_DIR}/../inputs/in.plugin.lmp -log none
                   -var plugin $<TARGET_FILE:thmc_plugin>)
  set_tests_properties(thmc_lammps_plugin_load PROPERTIES PASS_REGULAR_EXPRESSION "pair thmc: 1 bonds formed")
endif()

# 7. Depressurisation (inputs/in.depressurisation.lmp), short: 108 grains cemented at 278 K, 10 MPa,
#    3 wt%, held at 0.5 MPa isotropic effective stress while P falls 10 -> 4.5 MPa in steps of
#    0.5 MPa. depressurisation_check reads the table and evaluates the library's L at each row's P: no
#    bond breaks while P >= P_L0 + 0.5 MPa (P_L0 = 4.72 MPa: the largest P with L = 0), bonds are
#    left at the last increment with L > 0, and none on the rows with L = 0 (no strength), all
#    counted as broken at L = 0. The same run without environment updates (update 0: the bonds keep
#    their formation strength) must fail the check.
add_executable(thmc_lammps_depressurisation_check depressurisation_check.cpp)
target_link_libraries(thmc_lammps_depressurisation_check PRIVATE thmc::thmc)
target_compile_options(thmc_lammps_depressurisation_check PRIVATE ${_thmc_lammps_warnings})
target_compile_features(thmc_lammps_depressurisation_check PRIVATE cxx_std_17)
set(_depress_deck ${CMAKE_CURRENT_SOURCE_DIR}/../inputs/in.depressurisation.lmp)
set(_depress_args -var normalisation published -var n 3 -var stress 0.5e6 -var dP 0.5e6 -var P1 4.5e6 -var max_steps 20000)
foreach(variant depressurisation depressurisation_update0)
  set(_extra)
  if(variant STREQUAL depressurisation_update0)
    set(_extra -var update 0)
  endif()
  add_test(NAME ${_t}run_${variant}
           COMMAND ${_lmp} -in ${_depress_deck} -log ${_runs}/${variant}.log -screen none ${_depress_args} ${_extra}
                   -var out ${_runs}/${variant} ${_lmp_args})
  set_tests_properties(${_t}run_${variant} PROPERTIES ENVIRONMENT "${_mpi_env}" FIXTURES_SETUP ${variant})
  add_test(NAME ${_t}${variant} COMMAND thmc_lammps_depressurisation_check ${_runs}/${variant}.csv 0.5e6 published)
  set_tests_properties(${_t}${variant} PROPERTIES FIXTURES_REQUIRED ${variant})
endforeach()
set_tests_properties(${_t}depressurisation PROPERTIES PASS_REGULAR_EXPRESSION "depressurisation check: passed")
set_tests_properties(${_t}depressurisation_update0 PROPERTIES PASS_REGULAR_EXPRESSION "FAILED: bonds intact at L = 0")
