#!/usr/bin/env bash
# Instructions per contact update for each model variant, counted by callgrind (deterministic).
# Usage: bench/instruction_count.sh [build-dir]   (default build/release)
set -euo pipefail
build="${1:-build/release}"
exe="$build/bench/thmc_instruction_count"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target thmc_instruction_count)"; exit 1; }
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$1" "$2" 2>&1 | awk '/refs:/ {gsub(",", "", $4); print $4}'; }
setup=$(count setup 0)
printf "%-30s %s\n" variant instructions/update
for v in particle particle-no-rolling-twisting bonded bonded-overlap bonded-no-rolling-twisting broken-overlap \
         bonded-environment-updates; do
  total=$(count "$v" 100)
  printf "%-30s %d\n" "$v" $(( (total - setup) / 100000 ))
done
