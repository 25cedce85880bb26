#!/usr/bin/env bash
# The dense-bed benchmark of issue 3, tilth and LIGGGHTS one after the other on the same
# machine and the same initial positions; prints both throughputs and their ratio.
# usage: tools/bench/dense_bed/run.sh [BUILD_DIR]   (default: build, configured Release)
# Run it on a quiet machine: the two codes share its cores.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
build="$(cd "${1:-$repo/build}" && pwd)"
bash "$repo/tools/setup.sh" liggghts openmpi-bin
cmake --build "$build" --target dense_bed_bench dense_bed_liggghts_input -j"$(nproc)"
out="$(mktemp -d /tmp/dense_bed.XXXXXX)"
echo "== load before: $(cut -d' ' -f1-3 /proc/loadavg)"
# Why passive: spinning OpenMP threads lose badly on a shared machine (docs/physics.md).
OMP_WAIT_POLICY=passive "$build/tools/bench/dense_bed/dense_bed_bench" --threads "$(nproc)" | tee "$out/tilth.txt"
TILTH_PEER_BUILD="$build" bash "$repo/tools/bench/peer/run_liggghts.sh" --np "$(nproc)" --dir "$out/liggghts" | tee "$out/liggghts.txt"
echo "== load after: $(cut -d' ' -f1-3 /proc/loadavg)"
t=$(grep -m1 '^particle-steps/s:' "$out/tilth.txt" | awk '{print $2}')
l=$(grep -m1 '^particle-steps per second:' "$out/liggghts.txt" | awk '{print $4}')
awk -v t="$t" -v l="$l" 'BEGIN { printf "ratio tilth / LIGGGHTS: %.2f (%.4g vs %.4g particle-steps/s)\n", t / l, t, l }'
echo "outputs in $out"
