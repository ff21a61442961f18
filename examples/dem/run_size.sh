#!/usr/bin/env bash
# Size effect (geometric reading of L): the IC test, and optionally CSR and CTC, at 0, 3, 6, 10 wt%
# for samples of N spheres and sample seed S, one run at a time, every run cached in OUT/nN_sS/
# (a run whose summary.json exists is skipped; one stopped half-way resumes from its checkpoint).
# Rerun it to continue or to collect; then /usr/bin/python3 examples/dem/size_report.py OUT
#   examples/dem/run_size.sh                       # the default order (below)
#   examples/dem/run_size.sh 1500:1 1500:2         # groups N:SEED (IC at all four salinities)
#   examples/dem/run_size.sh 40000:1:10,0          # N:SEED:W,W,... (only these salinities)
#   examples/dem/run_size.sh 10000:1:0,3,6,10:csr0.3,csr0.6,ctc3
#                                                  # N:SEED:WS:TESTS, TESTS from ic, csrETA, ctcMPa
#   THMC_SIZE_OUT=build/dem_size THMC_DEM=...      # output directory, binary
# Default order: 10,000 spheres seed 1; 40,000 at 10 and 0 wt% (the ratio); 10,000 seeds 2 and 3;
# 40,000 at 6 and 3 wt%; 1,500 spheres seeds 1-3.
# IC and CSR load the cube OUT/nN_sS/sample; CTC loads a 1:1:2 prism OUT/nN_sS/sample_prism
# (same seed and preparation; the paper's 5.5 x 5.5 x 11 mm shape).
# The binary is copied once to OUT/bin/thmc_dem, so that every size runs the same build even while
# build/release is rebuilt (delete OUT/bin to take a new one; cached runs stay as they are).
# Measured here (2 cores shared with other jobs): 1,500 spheres 16-57 s wall per IC run, 10,000
# spheres 3-6 min, 40,000 spheres about 4x that.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
out="${THMC_SIZE_OUT:-build/dem_size}"
src="${THMC_DEM:-build/release/examples/dem/thmc_dem}"
scenes=examples/dem/scenes
groups=("$@")
[ ${#groups[@]} -gt 0 ] || groups=(10000:1 40000:1:10,0 10000:2 10000:3 40000:1:6,3 1500:1 1500:2 1500:3)
mkdir -p "$out/bin"
if [ ! -x "$out/bin/thmc_dem" ]; then
  [ -x "$src" ] || { echo "build first: cmake --build build/release --target thmc_dem"; exit 1; }
  cp "$src" "$out/bin/thmc_dem.tmp" && mv "$out/bin/thmc_dem.tmp" "$out/bin/thmc_dem"
  git rev-parse HEAD > "$out/bin/revision" 2>/dev/null || true
fi
dem="$out/bin/thmc_dem"

# run DIR SCENE ARGS...: one thmc_dem run into DIR unless DIR/summary.json exists.
run() {
  local dir=$1 scene=$2; shift 2
  if [ -f "$dir/summary.json" ]; then echo "cached  $dir"; return 0; fi
  local t0; t0=$(date +%s)
  echo "start   $dir  ($(date +%H:%M:%S))"
  if [ -f "$dir/checkpoint.bin" ]; then
    "$dem" --restart "$dir/checkpoint.bin" output.progress_interval=60 2>> "$dir/stderr.log"
  else
    mkdir -p "$dir"
    "$dem" --config "$scene" "$@" output.dir="$dir" output.progress_interval=60 \
      output.checkpoint_interval=20000 2> "$dir/stderr.log"
  fi
  echo "done    $dir  ($(( $(date +%s) - t0 )) s wall)"
}

for g in "${groups[@]}"; do
  IFS=: read -r n seed ws tests <<< "$g"
  ws=${ws:-0,3,6,10}
  tests=${tests:-ic}
  base="$out/n${n}_s${seed}"
  common=(sample.particles="$n" sample.seed="$seed")
  cube=0 prism=0
  for t in ${tests//,/ }; do
    case $t in
      ic|csr*) cube=1 ;;
      ctc*) prism=1 ;;
      *) echo "unknown test '$t' (ic, csrETA, ctcMPa)"; exit 2 ;;
    esac
  done
  [ $cube = 0 ] || run "$base/sample" "$scenes/ic.cfg" "${common[@]}" test=prepare
  [ $prism = 0 ] || run "$base/sample_prism" "$scenes/ctc.cfg" "${common[@]}" test=prepare
  for t in ${tests//,/ }; do
    for w in ${ws//,/ }; do
      law=(hydrate.normalisation=geometric hydrate.salinity="$w")
      case $t in
        ic) run "$base/ic_w$w" "$scenes/ic.cfg" "${common[@]}" sample.file="$base/sample/sample.bin" "${law[@]}" ;;
        csr*) run "$base/${t}_w$w" "$scenes/csr.cfg" "${common[@]}" sample.file="$base/sample/sample.bin" \
                "${law[@]}" load.stress_ratio="${t#csr}" ;;
        ctc*) run "$base/${t}_w$w" "$scenes/ctc.cfg" "${common[@]}" sample.file="$base/sample_prism/sample.bin" \
                "${law[@]}" load.confining_stress="${t#ctc}e6" ;;
      esac
    done
  done
done
