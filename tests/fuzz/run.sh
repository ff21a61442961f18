#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, -fsanitize=fuzzer,address,undefined) into build/fuzz and
# runs each on its corpus tests/fuzz/corpus/<target>/ (replayed first: every kept input is also a
# regression test). Any finding (crash, sanitizer report, contract violation, timeout, leak)
# fails the script.
#
#   tests/fuzz/run.sh                         # short run: 60 s in all, split over the targets
#   tests/fuzz/run.sh --time 3600             # the same with another total time (s)
#   tests/fuzz/run.sh --per-target 600 fuzz_kernel   # one target for 10 minutes
#   tests/fuzz/run.sh --merge                 # fold the inputs found (build/fuzz/work) into
#                                             # tests/fuzz/corpus, minimised with -merge=1
#   tests/fuzz/run.sh --build-only
# New inputs go to build/fuzz/work/<target>/, findings to build/fuzz/findings/<target>/, logs
# to build/fuzz/logs/<target>.log. CXX (default clang++-14) picks the compiler.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
build="$root/build/fuzz"
all_targets=(fuzz_hydrate fuzz_bond fuzz_host fuzz_kernel fuzz_dem_config fuzz_dem_checkpoint)

total=60
per_target=""
merge=0
build_only=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --time) total="$2"; shift 2 ;;
    --per-target) per_target="$2"; shift 2 ;;
    --merge) merge=1; shift ;;
    --build-only) build_only=1; shift ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    fuzz_*) targets+=("$1"); shift ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

cxx="${CXX:-clang++-14}"
if ! command -v "$cxx" > /dev/null; then
  echo "run.sh: $cxx not found (Debian package clang-14; .ci/install-deps installs it)" >&2
  exit 1
fi
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j"${THMC_JOBS:-$(nproc)}" --target "${targets[@]}"
[ "$build_only" -eq 0 ] || exit 0

mkdir -p "$build/logs"
if [ "$merge" -eq 1 ]; then
  for t in "${targets[@]}"; do
    corpus="$root/tests/fuzz/corpus/$t"
    mkdir -p "$corpus" "$build/work/$t"
    rm -rf "$corpus.merged" && mkdir -p "$corpus.merged"
    # regression inputs of past findings (regress-*) and seeds (seed_*) are kept as they are; the
    # merge adds what brings coverage beyond them
    find "$corpus" -maxdepth 1 -type f \( -name 'regress-*' -o -name 'seed_*' \) -exec cp {} "$corpus.merged/" \;
    # candidates: the corpus and the new inputs up to 4 KB (the seeds stand for the larger ones)
    rm -rf "$build/candidates/$t" && mkdir -p "$build/candidates/$t"
    find "$corpus" "$build/work/$t" -maxdepth 1 -type f -size -4097c -exec cp {} "$build/candidates/$t/" \;
    # -use_counters=0: an input is kept for a new edge, not for a new hit count of an edge (a
    # corpus of a few hundred KB in all; fuzzing grows the counts back in minutes)
    "$build/$t" -merge=1 -use_counters=0 -timeout=10 "$corpus.merged" "$build/candidates/$t" \
      > "$build/logs/$t.merge.log" 2>&1 ||
      { tail -30 "$build/logs/$t.merge.log" >&2; exit 1; }
    rm -rf "$corpus" && mv "$corpus.merged" "$corpus"
    echo "$t: $(ls "$corpus" | wc -l) inputs, $(( $(cat "$corpus"/* | wc -c) / 1024 )) KB"
  done
  exit 0
fi

seconds="${per_target:-$(( total / ${#targets[@]} ))}"
[ "$seconds" -ge 1 ] || seconds=1
failed=()
for t in "${targets[@]}"; do
  corpus="$root/tests/fuzz/corpus/$t"
  mkdir -p "$corpus" "$build/work/$t" "$build/findings/$t"
  log="$build/logs/$t.log"
  # first corpus directory: where new inputs go (kept out of the repository until --merge)
  if "$build/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/findings/$t/" "$build/work/$t" "$corpus" > "$log" 2>&1; then
    execs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)"
    echo "$t: ok, ${execs:-?} executions in ${seconds} s"
  else
    echo "$t: FINDING (log $log, input in $build/findings/$t/)" >&2
    grep -E '^====|ERROR:|SUMMARY:|runtime error' "$log" | head -10 >&2 || true
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzzing: no findings"
