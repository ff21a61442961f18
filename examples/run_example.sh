#!/usr/bin/env bash
# Sets up (a compiler and CMake, from Debian), builds the one example program in Release (the
# library alone: no tests, benchmarks or reference DEM) and prints the bond-property tables.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
.ci/install-packages g++ cmake make
build=build/first_look
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTHMC_BUILD_TESTS=OFF -DTHMC_BUILD_BENCHMARKS=OFF \
      -DTHMC_BUILD_EXAMPLES=ON -DTHMC_CUDA_CHECK=OFF >/dev/null
cmake --build "$build" --target thmc_bond_table -j"$(nproc)"
"$build/examples/thmc_bond_table"
