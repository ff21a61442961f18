# The pybind11 extension thmc._core, for development builds inside the CMake tree
# (cmake -DTHMC_BUILD_PYTHON=ON -DPython_EXECUTABLE=/usr/bin/python3). The package itself is built
# and installed by pip from the root pyproject.toml (see python/README.md); this target builds the
# same sources into <build>/python/thmc/, next to a copy of the pure-Python files, so that
# PYTHONPATH=<build>/python imports it.
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(thmc_python MODULE
  src/bindings/module.cpp
  src/bindings/hydrate.cpp
  src/bindings/bond.cpp
  src/bindings/law.cpp
  src/bindings/law_testing.cpp
  src/bindings/internal.cpp
  src/bindings/bench_loop.cpp)
target_link_libraries(thmc_python PRIVATE thmc::thmc thmc_project_options)
set_target_properties(thmc_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/thmc)
add_custom_target(thmc_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/src/thmc ${CMAKE_CURRENT_BINARY_DIR}/thmc
  COMMENT "Copying the pure-Python files of thmc")
