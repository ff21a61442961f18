#!/usr/bin/env bash
# The main job: sets up (the Debian packages it needs: a compiler, CMake, nlohmann-json, numpy and
# matplotlib for the plots), builds the reference DEM (Release, build/release), runs
# the default scene -- isotropic compression of a ~1,500-sphere hydrate-bonded sample at 0, 3, 6 and
# 10 wt% NaCl, for both readings of the stability distance L -- prints the structural-yield table
# against the paper's 8.39 / 7.30 / 4.46 / 2.30 MPa and writes the plots.
#
#   examples/run_main.sh                 # outputs in build/dem_main (THMC_DEM_OUT to change)
#   THMC_DEM_NORMALISATIONS=geometric examples/run_main.sh    # one reading only (half the time)
#   THMC_DEM_PARTICLES=1000 examples/run_main.sh              # a smaller sample
#   THMC_DEM_BUILD=build/mine examples/run_main.sh            # another build directory
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
.ci/install-packages g++ cmake make nlohmann-json3-dev python3-numpy python3-matplotlib
jobs="${THMC_JOBS:-$(nproc)}"
out="${THMC_DEM_OUT:-build/dem_main}"
particles="${THMC_DEM_PARTICLES:-1500}"
normalisations="${THMC_DEM_NORMALISATIONS:-geometric published}"
build="${THMC_DEM_BUILD:-build/release}"

echo "== build (Release, $build)"
# (the parts whose packages are missing here, the tests and benchmarks, are skipped, one line each)
log=$(mktemp)
if ! cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTHMC_WERROR=ON > "$log" 2>&1; then
  cat "$log"; rm -f "$log"; exit 1
fi
grep "skipped" "$log" || true
rm -f "$log"
cmake --build "$build" --target thmc_dem -j"$jobs"
dem="$build/examples/dem/thmc_dem"
scene=examples/dem/scenes/ic.cfg

start=$(date +%s)
rm -rf "$out"
mkdir -p "$out"
echo "== sample: $particles spheres, 1-D compression to 200 kPa"
"$dem" --config "$scene" test=prepare sample.particles="$particles" output.dir="$out/sample" \
  output.progress_interval=10

echo "== isotropic compression to 40 MPa: w = 0, 3, 6, 10 wt%, L: $normalisations ($jobs at a time)"
runs=()
for n in $normalisations; do
  for w in 0 3 6 10; do runs+=("$n $w"); done
done
printf '%s\n' "${runs[@]}" | xargs -P "$jobs" -L 1 sh -c '
  "$0" --config "$1" sample.particles="$2" sample.file="$3/sample/sample.bin" hydrate.normalisation="$4" \
       hydrate.salinity="$5" output.dir="$3/ic_$4_w$5" output.progress_interval=20 2>&1 |
    sed "s/^/[$4 w=$5] /"' "$dem" "$scene" "$particles" "$out"

echo "== results ($(( $(date +%s) - start )) s)"
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" examples/dem/plot.py "$out"
