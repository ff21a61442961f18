# Examples: the reference DEM (examples/dem) and small host programs.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/CMakeLists.txt)
  add_subdirectory(dem)
endif()

# The bond-property table (examples/bond_table.cpp), when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bond_table.cpp)
  add_executable(thmc_bond_table bond_table.cpp)
  target_link_libraries(thmc_bond_table PRIVATE thmc::thmc thmc_project_options)
endif()
