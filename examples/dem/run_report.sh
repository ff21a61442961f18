#!/usr/bin/env bash
# Reproduces examples/dem/REPORT.md: IC, CSR (eta = 0.3, 0.6, 0.9) and CTC (sigma3 = 1, 3, 5 MPa)
# at 0, 3, 6, 10 wt% NaCl for both L normalisations, plus the pure-sand references; then tables and
# plots. 63 runs of 1,500 spheres: about 34 CPU-minutes (run examples/run_main.sh first: it builds).
#   examples/dem/run_report.sh [OUT]      # default build/dem_report
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
jobs="${THMC_JOBS:-$(nproc)}"
out="${1:-build/dem_report}"
dem="${THMC_DEM:-build/release/examples/dem/thmc_dem}"
export dem
scenes=examples/dem/scenes
[ -x "$dem" ] || { echo "build first: examples/run_main.sh (or cmake --build build/release --target thmc_dem)"; exit 1; }
mkdir -p "$out"

# Two samples: a cube for IC and CSR, a 1:1:2 prism for CTC (same seed, 1-D compression to 200 kPa).
"$dem" --config $scenes/ic.cfg test=prepare output.dir="$out/sample_cube" output.progress_interval=0 &
"$dem" --config $scenes/ctc.cfg test=prepare output.dir="$out/sample_prism" output.progress_interval=0 &
wait

{
  for n in geometric published; do
    for w in 0 3 6 10; do
      echo "$scenes/ic.cfg cube ic_${n}_w$w hydrate.normalisation=$n hydrate.salinity=$w"
      for eta in 0.3 0.6 0.9; do
        echo "$scenes/csr.cfg cube csr${eta}_${n}_w$w hydrate.normalisation=$n hydrate.salinity=$w load.stress_ratio=$eta"
      done
      for s3 in 1e6 3e6 5e6; do
        echo "$scenes/ctc.cfg prism ctc${s3}_${n}_w$w hydrate.normalisation=$n hydrate.salinity=$w load.confining_stress=$s3"
      done
    done
  done
  echo "$scenes/ic.cfg cube ic_sand hydrate.enabled=false"
  for eta in 0.3 0.6 0.9; do echo "$scenes/csr.cfg cube csr${eta}_sand hydrate.enabled=false load.stress_ratio=$eta"; done
  for s3 in 1e6 3e6 5e6; do echo "$scenes/ctc.cfg prism ctc${s3}_sand hydrate.enabled=false load.confining_stress=$s3"; done
} | xargs -P "$jobs" -L 1 sh -c '
  scene=$1 sample=$2 name=$3; shift 3
  [ -f "$0/$name/summary.json" ] && exit 0        # finished before: keep
  "$dem" --config "$scene" sample.file="$0/sample_$sample/sample.bin" output.dir="$0/$name" \
         output.progress_interval=0 output.checkpoint_interval=200000 "$@" && echo "done $name"' "$out"
/usr/bin/python3 examples/dem/plot.py "$out" --markdown
