#!/usr/bin/env bash
# Sets up (Debian packages) and runs every test: the C++ suite in a -Werror Release build and in a
# Debug build under AddressSanitizer + UndefinedBehaviorSanitizer (library and reference DEM), the
# LAMMPS adapter's tests, the libFuzzer targets (60 s), then the Python tests.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
.ci/install-deps
jobs="${THMC_JOBS:-$(nproc)}"

echo "== C++: Release, -Werror"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DTHMC_WERROR=ON -DTHMC_REQUIRE_ALL=ON
cmake --build build/release -j"$jobs"
ctest --test-dir build/release --output-on-failure -j"$jobs"

if [ -f examples/lammps/CMakeLists.txt ]; then
  echo "== LAMMPS adapter (Release): Debian's LAMMPS, styles in the driver thmc_lmp"
  cmake -S examples/lammps -B build/lammps -DCMAKE_BUILD_TYPE=Release
  cmake --build build/lammps -j"$jobs"
  ctest --test-dir build/lammps --output-on-failure
  # LAMMPS 4 Feb 2025 with PLUGIN, built once into a cache (the first run: about 25 min on 2 cores)
  echo "== LAMMPS adapter (Release): LAMMPS 4 Feb 2025, the plugin thmc.so"
  THMC_JOBS="$jobs" examples/lammps/install-lammps.sh
  lammps_prefix=$(examples/lammps/install-lammps.sh --print-prefix)
  cmake -S examples/lammps -B build/lammps2025 -DCMAKE_BUILD_TYPE=Release -DLAMMPS_ROOT="$lammps_prefix"
  cmake --build build/lammps2025 -j"$jobs"
  ctest --test-dir build/lammps2025 --output-on-failure
fi

echo "== C++: Debug, AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Debug -DTHMC_SANITIZE=ON -DTHMC_WERROR=ON -DTHMC_REQUIRE_ALL=ON \
      -DTHMC_BUILD_BENCHMARKS=OFF
cmake --build build/asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j"$jobs"

# ---- fuzzing: every libFuzzer target (tests/fuzz) replays its corpus, then fuzzes; 60 s in all.
# Any finding (crash, sanitizer report, contract violation) fails the run.
echo "== Fuzzing: libFuzzer targets, 60 s in all (tests/fuzz/run.sh)"
tests/fuzz/run.sh --time 60

if [ -f python/pyproject.toml ] || [ -f pyproject.toml ]; then
  echo "== Python"
  python/setup_venv.sh
  .venv/bin/python -m pytest -q python/tests
fi
echo "== all tests passed"
