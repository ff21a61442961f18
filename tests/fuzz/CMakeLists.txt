# libFuzzer targets (clang only): tests/fuzz/run.sh configures this directory into build/fuzz.
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build/fuzz
# Every target is built with -fsanitize=fuzzer,address,undefined; the reference DEM's sources
# (examples/dem) are compiled by its own CMakeLists.txt with the same instrumentation.
cmake_minimum_required(VERSION 3.21)
project(thmc_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()

get_filename_component(THMC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# thmc and the reference DEM's core library, nothing else of the project.
set(THMC_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(THMC_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
set(THMC_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
set(THMC_INSTALL OFF CACHE BOOL "" FORCE)
set(THMC_WERROR ON CACHE BOOL "" FORCE)
set(THMC_SANITIZE OFF CACHE BOOL "" FORCE)   # the sanitizers come from the flags below
set(THMC_DEM_NATIVE OFF CACHE BOOL "" FORCE) # portable code; the fuzzer does not time anything

# Coverage instrumentation and sanitizers for everything compiled here (the DEM included).
string(APPEND CMAKE_CXX_FLAGS
  " -g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
string(APPEND CMAKE_EXE_LINKER_FLAGS " -fsanitize=address,undefined")

add_subdirectory(${THMC_ROOT} thmc)
add_subdirectory(${THMC_ROOT}/examples/dem dem)

set(THMC_FUZZ_TARGETS fuzz_hydrate fuzz_bond fuzz_host fuzz_kernel fuzz_dem_config fuzz_dem_checkpoint)
foreach(target IN LISTS THMC_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE thmc::thmc thmc_project_options)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_dem_config PRIVATE thmc_dem_core)
target_link_libraries(fuzz_dem_checkpoint PRIVATE thmc_dem_core)
