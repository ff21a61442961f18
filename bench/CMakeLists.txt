
# -march=native for the benchmarks only (off by default: figures are then for portable x86-64 code).
option(THMC_BENCH_NATIVE "Build the benchmarks with -march=native" OFF)
add_library(thmc_bench_options INTERFACE)
target_link_libraries(thmc_bench_options INTERFACE thmc_project_options)
if(THMC_BENCH_NATIVE)
  target_compile_options(thmc_bench_options INTERFACE -march=native)
endif()

# The Google Benchmark programs (the instruction counts and accuracy tables below need no package).
thmc_optional_package(_thmc_have_benchmark benchmark "the Google Benchmark programs" libbenchmark-dev)
if(_thmc_have_benchmark)
  add_executable(thmc_contact_bench contact_bench.cpp batch_bench.cpp)
  target_link_libraries(thmc_contact_bench PRIVATE thmc::thmc thmc_bench_options benchmark::benchmark)
  add_executable(thmc_physics_bench physics_bench.cpp)
  target_link_libraries(thmc_physics_bench PRIVATE thmc::thmc thmc_bench_options benchmark::benchmark)
endif()

add_executable(thmc_accuracy_cost accuracy_cost.cpp)
target_link_libraries(thmc_accuracy_cost PRIVATE thmc::thmc thmc_bench_options)
target_include_directories(thmc_accuracy_cost PRIVATE ${PROJECT_SOURCE_DIR}/tests)


add_executable(thmc_instruction_count instruction_count.cpp)
target_link_libraries(thmc_instruction_count PRIVATE thmc::thmc thmc_bench_options)

add_executable(thmc_batch_instruction_count batch_instruction_count.cpp)
target_link_libraries(thmc_batch_instruction_count PRIVATE thmc::thmc thmc_bench_options)
# The same with the energy budget compiled in, in a binary of its own: sharing one would change
# the inlining of the other variants' code (measured: +56 instructions per bonded block update).
add_executable(thmc_batch_instruction_count_energy batch_instruction_count.cpp)
target_compile_definitions(thmc_batch_instruction_count_energy PRIVATE THMC_BENCH_ENERGY_BUDGET=1)
target_link_libraries(thmc_batch_instruction_count_energy PRIVATE thmc::thmc thmc_bench_options)
add_executable(thmc_instruction_count_energy instruction_count.cpp)
target_compile_definitions(thmc_instruction_count_energy PRIVATE THMC_BENCH_ENERGY_BUDGET=1)
target_link_libraries(thmc_instruction_count_energy PRIVATE thmc::thmc thmc_bench_options)

add_executable(thmc_float_accuracy float_accuracy.cpp)
target_link_libraries(thmc_float_accuracy PRIVATE thmc::thmc thmc_bench_options)
