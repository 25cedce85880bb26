#!/usr/bin/env bash
# Alternating A/B timing of two dense_bed_bench binaries from one saved bed: on a shared VM
# one run varies by +/- 15 %, so a change is judged over rounds that alternate A and B.
# usage: tools/bench/dense_bed/ab.sh ROUNDS THREADS BED BIN_A BIN_B [BENCH_OPTIONS...]
#   BED: a settled bed (dense_bed_bench --save-bed BED); prints, per binary, the mean and the
#   least of the 1000-step timings and every timing in run order.
set -euo pipefail
[[ $# -ge 5 ]] || { sed -n 2,6p "$0" >&2; exit 2; }
rounds=$1 threads=$2 bed=$3 a=$4 b=$5
shift 5
for ((k = 0; k < rounds; ++k)); do
  for bin in "$a" "$b"; do
    s=$(OMP_WAIT_POLICY=passive "$bin" --threads "$threads" --load-bed "$bed" "$@" |
      grep -oE 'timed: [0-9]+ steps in [0-9.]+' | awk '{ print $5 }')
    echo "$bin $s"
  done
done | awk '{ v[$1] = v[$1] " " $2; s[$1] += $2; n[$1]++
              if (!($1 in m) || $2 < m[$1]) m[$1] = $2 }
  END { for (b in v) printf "%s: mean %.3f s, least %.3f s [%s ]\n", b, s[b] / n[b], m[b], v[b] }'
