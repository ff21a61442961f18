#!/usr/bin/env bash
# Writes the seeds of fuzz_dem_checkpoint (tests/fuzz/corpus/fuzz_dem_checkpoint/seed_*.bin) with the
# reference DEM built by tests/fuzz/run.sh (build/fuzz/dem/thmc_dem): a 12-sphere IC run checkpointed
# during the 1-D compression, and one just after hydrate formation (15 bonds, loading stage). Rows
# are sampled only around the formation, which keeps the files small (7 KB and 14 KB). Rerun it
# after a change of the checkpoint format.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
dem="$root/build/fuzz/dem/thmc_dem"
out="$root/tests/fuzz/corpus/fuzz_dem_checkpoint"
[ -d "$root/build/fuzz" ] || { echo "make_checkpoint_seeds.sh: configure it first (tests/fuzz/run.sh --build-only)" >&2; exit 1; }
cmake --build "$root/build/fuzz" --target thmc_dem -j2 > /dev/null  # the seeds must be this tree's format
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
scene=(test=ic sample.particles=12 hydrate.saturation=0.2 output.progress_interval=0)
# (each run stops at numerics.max_steps: exit status 3)
stopped() { "$@" > /dev/null 2>&1 || [ $? -eq 3 ]; }
stopped "$dem" "${scene[@]}" numerics.max_steps=300 output.checkpoint_interval=300 output.dir="$tmp/a"
stopped "$dem" "${scene[@]}" numerics.max_steps=27000 output.checkpoint_interval=27000 output.sample_interval=100000 \
  output.dir="$tmp/b"
stopped "$dem" --restart "$tmp/b/checkpoint.bin" numerics.max_steps=29000 output.sample_interval=100 \
  output.checkpoint_interval=29000 output.dir="$tmp/c"
mkdir -p "$out"
cp "$tmp/a/checkpoint.bin" "$out/seed_compress_1d.bin"
cp "$tmp/c/checkpoint.bin" "$out/seed_bonded_load.bin"
ls -l "$out"/seed_*.bin
