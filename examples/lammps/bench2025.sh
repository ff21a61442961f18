#!/usr/bin/env bash
# Throughput of pair thmc in LAMMPS 4 Feb 2025 (the plugin), against bond bpm/rotational (+ pair
# gran/hooke/history for the grains) on the same cemented sample and against pair granular with
# rolling and twisting on the same packing without bonds; 1 and 2 MPI ranks; memory per contact.
# A benchmark, not a test. Deck: inputs/in.bench.lmp (see its header for the sample and the runs).
#
# Usage: examples/lammps/bench2025.sh [BUILD_DIR] [CELLS] [STEPS] [REPEATS]
#   BUILD_DIR: where thmc.so was built against install-lammps.sh's LAMMPS (default build/lammps2025)
#   CELLS: FCC cells per side (default 19: 27436 grains, about 100k bonds); STEPS (default 200)
#   REPEATS: runs of every case, interleaved; medians are reported (default 3)
#
# Figures, per style and rank count (medians over the repeats):
#   contacts   force-carrying contacts: bonded or overlapping pairs (thmc's count at the start;
#              bpm: its bonds + the overlapping unbonded pairs, the same set; granular: overlapping)
#   listed     pairs in the pair style's neighbor list (LAMMPS "Total # of neighbors"); bpm's list
#              holds its bonded pairs too (skipped by the pair: special_bonds lj 0, coul 1)
#   force s    time in the force styles: the Pair section (+ the Bond section for bpm), average over ranks
#   bond s     the Bond section alone (bpm)
#   ns/c/step  force s x ranks / (contacts x steps): core time per force-carrying contact and step
#   loop s     wall time of the timed run; speed-up = loop s on 1 rank / on 2 ranks
#   B/contact  (peak RSS of the run - peak RSS of the same packing with pair_style zero) / contacts, 1 rank
# Row thmc is pair thmc's default kernel (batch: thmc::batch::PairBatcher), thmc_scalar its
# pair-by-pair kernel, thmc_float the default kernel with storage float (the history packed:
# thmc/compact.hpp). The rows thmc_idle and granular_idle are pair thmc and pair granular on a
# packing where every listed pair is apart and unbonded: their ns/c/step is per idle listed pair
# (what each listed-but-idle pair of the other rows costs). Then the kernels alone on pair thmc's
# own contacts (thmc/replay) against pair thmc.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build/lammps2025}
cells=${2:-19}
steps=${3:-200}
repeats=${4:-3}
prefix=$("$here/install-lammps.sh" --print-prefix)
lmp="$prefix/bin/lmp"
plugin="$build/thmc.so"
deck="$here/inputs/in.bench.lmp"
[ -x "$lmp" ] || { echo "bench2025.sh: $lmp not found (run examples/lammps/install-lammps.sh)"; exit 1; }
[ -f "$plugin" ] || { echo "bench2025.sh: $plugin not found (build examples/lammps in $build)"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# A rank that waits for its neighbour yields its core instead of spinning (matters where the cores
# are shared with other work; the same for every style).
export OMPI_MCA_mpi_yield_when_idle=${OMPI_MCA_mpi_yield_when_idle:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. The cemented sample: pair thmc forms the bonds (S_MH = 0.4); its atoms and bonds -> bpm data file.
"$lmp" -in "$deck" -log "$work/sample.log" -screen none -var plugin "$plugin" -var n "$cells" -var steps 0 \
       -var write_sample "$work/bench"
read -r bonds overlapping contacts < <(awk '/^bench counts:/ {print $4, $6, $8}' "$work/sample.log")
awk -v pairs="$work/bench.pairs" '
  BEGIN { nb = 0
          while ((getline line < pairs) > 0) { split(line, f, " ")
            if (f[3] == "1" && f[1] ~ /^[0-9]+$/) { nb++; bi[nb] = f[1]; bj[nb] = f[2] } } }
  /^ITEM: NUMBER OF ATOMS/ { getline; natoms = $1 }
  /^ITEM: BOX BOUNDS/ { for (k = 0; k < 3; k++) { getline; lo[k] = $1; hi[k] = $2 } }
  /^ITEM: ATOMS/ { atoms = 1; next }
  atoms { row[++n] = sprintf("%s 1 1 %s 2650.0 %s %s %s", $1, $5, $2, $3, $4) }
  END {
    print "thmc cemented sample for bond bpm/rotational (bench2025.sh)\n"
    print natoms " atoms"; print nb " bonds"; print "1 atom types"; print "1 bond types\n"
    print lo[0], hi[0], "xlo xhi"; print lo[1], hi[1], "ylo yhi"; print lo[2], hi[2], "zlo zhi\n"
    print "Atoms # bpm/sphere\n"; for (k = 1; k <= n; k++) print row[k]
    print "\nBonds\n"; for (k = 1; k <= nb; k++) print k, 1, bi[k], bj[k] }' "$work/bench.atoms" > "$work/bench.data"
echo "sample: $(awk '/ atoms$/ {print $1; exit}' "$work/bench.data") grains, $bonds bonds (thmc and bpm), $overlapping overlapping pairs, $contacts force-carrying contacts; $steps steps, $repeats repeats"

# 2. The timed runs, interleaved: repeat r runs every case once.
cases="thmc thmc_scalar thmc_float bpm granular idle granular_idle"
run_case() {  # CASE NP REPEAT (thmc_scalar: style thmc, kernel scalar; thmc_float: style thmc, storage float)
  local style=$1 kernel=batch storage=double np=$2 r=$3 log="$work/log.$1.$2.$3"
  case $1 in
    thmc_scalar) style=thmc kernel=scalar ;;
    thmc_float) style=thmc storage=float ;;
  esac
  local cmd=("$lmp" -in "$deck" -log "$log" -screen none -var plugin "$plugin" -var n "$cells" -var steps "$steps"
             -var style "$style" -var kernel "$kernel" -var storage "$storage" -var sample "$work/bench")
  if [ "$np" -eq 1 ]; then /usr/bin/time -f "%M" -o "$log.rss" "${cmd[@]}"; else mpirun -np "$np" "${cmd[@]}"; fi
}
for r in $(seq 1 "$repeats"); do
  for np in 1 2; do
    for style in $cases; do run_case "$style" "$np" "$r"; done
  done
  /usr/bin/time -f "%M" -o "$work/log.zero.1.$r.rss" "$lmp" -in "$deck" -log "$work/log.zero.1.$r" -screen none \
    -var plugin "$plugin" -var n "$cells" -var steps "$steps" -var style zero
  # pair thmc's timed run, then the kernels alone on its contacts (thmc/replay; a run of its own, as
  # the replay's copies of the states would count in the memory of the runs above)
  "$lmp" -in "$deck" -log "$work/log.replay.$r" -screen none -var plugin "$plugin" -var n "$cells" \
    -var steps "$steps" -var replay 5
done

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
# the last run section of a log: Pair (+ Bond) average, loop time, listed pairs
force_time() { awk -F'|' '/^Loop time/ {p = 0; b = 0} /^Pair / {p = $3 + 0} /^Bond / {b = $3 + 0} END {print p + b}' "$1"; }
bond_time() { awk -F'|' '/^Loop time/ {b = 0} /^Bond / {b = $3 + 0} END {print b}' "$1"; }
loop_time() { awk '/^Loop time of/ {t = $4} END {print t}' "$1"; }
listed() { awk '/^Total # of neighbors/ {n = $6} END {print n}' "$1"; }

zero_rss=$(for r in $(seq 1 "$repeats"); do cat "$work/log.zero.1.$r.rss"; done | median)
printf "\n%-13s %5s %9s %9s %9s %8s %10s %9s %8s %10s\n" style ranks contacts listed "force s" "bond s" "ns/c/step" "loop s" speed-up "B/contact"
for style in $cases; do
  case $style in
    granular) c=$overlapping ;;
    *) c=$contacts ;;
  esac
  declare -A loop1
  for np in 1 2; do
    f=$(for r in $(seq 1 "$repeats"); do force_time "$work/log.$style.$np.$r"; done | median)
    l=$(for r in $(seq 1 "$repeats"); do loop_time "$work/log.$style.$np.$r"; done | median)
    b=$(for r in $(seq 1 "$repeats"); do bond_time "$work/log.$style.$np.$r"; done | median)
    n=$(listed "$work/log.$style.$np.1")
    case $style in idle|granular_idle) c=$n ;; esac
    ns=$(awk -v t="$f" -v p="$np" -v c="$c" -v s="$steps" 'BEGIN {printf "%.1f", t * p / (c * s) * 1e9}')
    if [ "$np" -eq 1 ]; then
      loop1[$style]=$l
      rss=$(for r in $(seq 1 "$repeats"); do cat "$work/log.$style.1.$r.rss"; done | median)
      mem=$(awk -v a="$rss" -v z="$zero_rss" -v c="$c" 'BEGIN {printf "%.0f", (a - z) * 1024 / c}')
      speed="-"
    else
      mem="-"
      speed=$(awk -v a="${loop1[$style]}" -v b="$l" 'BEGIN {printf "%.2f", a / b}')
    fi
    label=$style; [ "$style" = idle ] && label="thmc_idle"
    printf "%-13s %5d %9s %9s %9.4g %8.4g %10s %9.4g %8s %10s\n" "$label" "$np" "$c" "$n" "$f" "$b" "$ns" "$l" "$speed" "$mem"
  done
done

# 3. The kernels alone on pair thmc's contacts (thmc/replay after a timed run of pair thmc, kernel
# batch, 1 rank: the contacts of its last step, in the list's order, states copied into one array;
# medians of 5 passes, then the median over the repeats), against that run's own time per contact.
replay() { awk -v k="$1" '/^thmc\/replay:/ {for (f = 1; f <= NF; f++) if ($f == k) v = $(f + 1)} END {print v}' "$2"; }
rb=$(for r in $(seq 1 "$repeats"); do replay batch "$work/log.replay.$r"; done | median)
rs=$(for r in $(seq 1 "$repeats"); do replay scalar "$work/log.replay.$r"; done | median)
pb=$(for r in $(seq 1 "$repeats"); do force_time "$work/log.replay.$r"; done | median)
ps=$(for r in $(seq 1 "$repeats"); do force_time "$work/log.thmc_scalar.1.$r"; done | median)
awk -v rb="$rb" -v rs="$rs" -v pb="$pb" -v ps="$ps" -v c="$contacts" -v s="$steps" 'BEGIN {
  nb = pb / (c * s) * 1e9; ns = ps / (c * s) * 1e9
  printf "\nkernel alone (thmc/replay, 1 rank): batch %.1f ns, scalar %.1f ns per contact\n", rb, rs
  printf "pair thmc / kernel alone: batch %.1f / %.1f = %.2f, scalar (its own runs) %.1f / %.1f = %.2f\n", nb, rb, nb / rb, ns, rs, ns / rs }'
