#!/usr/bin/env bash
# Builds the benchmarks in Release and runs them: contact-law variants, per-call physics
# functions, and the accuracy-versus-cost report (tables on stdout, CSV in build/bench-results/).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
out=build/bench-results
mkdir -p "$out"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release --target thmc_contact_bench thmc_physics_bench thmc_accuracy_cost -j"$(nproc)"
build/release/bench/thmc_contact_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/contact_bench.json" --benchmark_out_format=json
build/release/bench/thmc_physics_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/physics_bench.json" --benchmark_out_format=json
build/release/bench/thmc_accuracy_cost --csv "$out/accuracy_cost.csv"
