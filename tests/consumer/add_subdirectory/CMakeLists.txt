cmake_minimum_required(VERSION 3.21)
project(thmc_consumer_add_subdirectory LANGUAGES CXX)
add_subdirectory(${THMC_SOURCE_DIR} thmc)
# thmc is not top level here: its tests, benchmarks and examples must not be built.
if(TARGET thmc_odr_test OR THMC_BUILD_TESTS OR THMC_BUILD_BENCHMARKS OR THMC_BUILD_EXAMPLES)
  message(FATAL_ERROR "thmc built its own tests/benchmarks/examples as a subproject")
endif()
add_executable(thmc_consumer ../consumer.cpp)
target_link_libraries(thmc_consumer PRIVATE thmc::thmc)
