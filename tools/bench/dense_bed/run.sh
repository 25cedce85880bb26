#!/usr/bin/env bash
# The dense-bed benchmark of issue 3, tilth and LIGGGHTS one after the other on the same
# machine and the same initial positions; prints both throughputs and their ratio.
# usage: tools/bench/dense_bed/run.sh [BUILD_DIR] [ROUNDS] [TILTH_OPTIONS...]
#   BUILD_DIR  default: build, configured Release
#   ROUNDS     default 3: tilth then LIGGGHTS, repeated; each round's ratio and the median.
#              Why rounds: on a shared VM one run of either code varies by +/- 15 %
#              (docs/physics.md), so a single ratio says little.
#   TILTH_OPTIONS  passed to dense_bed_bench (e.g. --materials 3 --unfused)
# Run it on a quiet machine: the two codes share its cores.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
build="$(cd "${1:-$repo/build}" && pwd)"
rounds="${2:-3}"
shift $(($# < 2 ? $# : 2))
bash "$repo/tools/setup.sh" liggghts openmpi-bin
cmake --build "$build" --target dense_bed_bench dense_bed_liggghts_input -j"$(nproc)"
out="$(mktemp -d /tmp/dense_bed.XXXXXX)"
ratios=()
for ((r = 1; r <= rounds; ++r)); do
  echo "== round $r of $rounds, load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  # Why passive: spinning OpenMP threads lose badly on a shared machine (docs/physics.md).
  OMP_WAIT_POLICY=passive "$build/tools/bench/dense_bed/dense_bed_bench" --threads "$(nproc)" "$@" |
    tee "$out/tilth.$r.txt"
  TILTH_PEER_BUILD="$build" bash "$repo/tools/bench/peer/run_liggghts.sh" --np "$(nproc)" \
    --dir "$out/liggghts.$r" | tee "$out/liggghts.$r.txt"
  t=$(grep -m1 '^particle-steps/s:' "$out/tilth.$r.txt" | awk '{print $2}')
  l=$(grep -m1 '^particle-steps per second:' "$out/liggghts.$r.txt" | awk '{print $4}')
  ratios+=("$(awk -v t="$t" -v l="$l" 'BEGIN { printf "%.2f", t / l }')")
  awk -v r="$r" -v t="$t" -v l="$l" 'BEGIN {
    printf "round %d ratio tilth / LIGGGHTS: %.2f (%.4g vs %.4g particle-steps/s)\n", r, t / l, t, l }'
done
echo "== load after: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%s\n' "${ratios[@]}" | sort -n | awk '{ v[NR] = $1 } END {
  m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
  printf "ratio tilth / LIGGGHTS over %d rounds: median %.2f, range %.2f .. %.2f\n", NR, m, v[1], v[NR] }'
echo "outputs in $out"
