#!/usr/bin/env bash
# Sets up (Debian packages), builds in Release and prints the bond-property tables.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
.ci/install-deps
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release --target thmc_bond_table -j"$(nproc)"
build/release/examples/thmc_bond_table
