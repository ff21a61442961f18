find_package(benchmark REQUIRED)

add_executable(thmc_contact_bench contact_bench.cpp)
target_link_libraries(thmc_contact_bench PRIVATE thmc::thmc thmc_project_options benchmark::benchmark)

add_executable(thmc_accuracy_cost accuracy_cost.cpp)
target_link_libraries(thmc_accuracy_cost PRIVATE thmc::thmc thmc_project_options)
target_include_directories(thmc_accuracy_cost PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(thmc_physics_bench physics_bench.cpp)
target_link_libraries(thmc_physics_bench PRIVATE thmc::thmc thmc_project_options benchmark::benchmark)
