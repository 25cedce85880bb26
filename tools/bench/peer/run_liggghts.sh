#!/usr/bin/env bash
# LIGGGHTS side of tilth's dense-bed benchmark (issue 3, "Speed"): writes the input with
# dense_bed_liggghts_input, runs LIGGGHTS 3.8 on NP MPI ranks, and prints throughput,
# memory per particle and the settling checks read from the LIGGGHTS log.
#
# usage: tools/bench/peer/run_liggghts.sh [--short] [--dir DIR] [--np N] [--skin S_IN_RADII]
#                                          [--literal-rolling]
#   --short   200 settling + 100 timed steps (smoke test) instead of 3000 + 1000
#   --skin    neighbour skin in radii (default 0.15)
#   --literal-rolling  mu_r = 0.12 for all contacts (default doubles it between particles to
#             match tilth's lever arm; see dense_bed_liggghts_input.cpp)
#   --dir     where the data file, input script and logs go (default: a new temp dir, kept)
#   env TILTH_PEER_BUILD: CMake build dir holding the generator (default /work/main/build-peer)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
build="${TILTH_PEER_BUILD:-$repo/build}"
np=2
dir=""
skin=0.15
steps=()
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --short) steps=(--settle 200 --timed 100 --thermo 50); shift ;;
    --dir) dir="$2"; shift 2 ;;
    --np) np="$2"; shift 2 ;;
    --skin) skin="$2"; shift 2 ;;
    --literal-rolling) extra+=(--literal-rolling); shift ;;
    *) echo "usage: $0 [--short] [--dir DIR] [--np N] [--skin S_IN_RADII] [--literal-rolling]" >&2
       exit 2 ;;
  esac
done
[[ -n "$dir" ]] || dir="$(mktemp -d /tmp/dense_bed_liggghts.XXXXXX)"
mkdir -p "$dir"

# The generator: the CMake target if built; else build it (-j1, shared machine); else, if the
# tree does not configure, compile the single file directly (it needs only the std library).
gen="$build/tools/bench/peer/dense_bed_liggghts_input"
if [[ ! -x "$gen" ]]; then
  if ! { [[ -f "$build/CMakeCache.txt" ]] ||
         cmake -S "$repo" -B "$build" -DTILTH_WERROR=ON -DCMAKE_BUILD_TYPE=Release >/dev/null; } ||
     ! cmake --build "$build" --target dense_bed_liggghts_input -j1 >/dev/null 2>&1; then
    echo "note: CMake build failed; compiling the generator directly" >&2
    gen="$dir/dense_bed_liggghts_input"
    "${CXX:-c++}" -std=c++20 -O2 -I"$repo/tools/bench" \
      "$repo/tools/bench/peer/dense_bed_liggghts_input.cpp" -o "$gen"
  fi
fi
"$gen" "$dir" --skin "$skin" "${steps[@]}" "${extra[@]}" >/dev/null

cd "$dir"
echo "load before: $(uptime)"
# /usr/bin/time per rank: peak resident set of each LIGGGHTS process (a second memory figure).
mpirun --allow-run-as-root -np "$np" /usr/bin/time -f "rank_maxrss_kb %M" \
  liggghts -in in.dense_bed -log log.liggghts >screen.txt 2>stderr.txt || {
  echo "LIGGGHTS failed, see $dir/screen.txt and $dir/stderr.txt" >&2; exit 1; }
echo "load after:  $(uptime)"

awk -v np="$np" -v dir="$dir" '
  /^ *[0-9]+ atoms$/ && n0 == "" { n0 = $1 }
  /^Memory usage per processor/ { mem = $6 }
  /^Loop time of/ { loops++; t = $4; procs = $6; nsteps = $9; natoms = $12; last_row = row }
  /^ *Step / { for (i = 1; i <= NF; i++) col[$i] = i; header = 1; next }
  /^Loop time of|^WARNING/ { header = 0 }
  /Lost atoms/ { lost_warn++ }
  header && $1 ~ /^[0-9]+$/ { row = $0 }
  END {
    if (loops < 2) { print "error: fewer than two runs in " dir "/log.liggghts"; exit 1 }
    split(last_row, f, " ")
    ke = f[col["KinEng"]]; rke = f[col["rke"]]
    printf "log:                      %s/log.liggghts\n", dir
    printf "particles:                %d (read %d)\n", natoms, n0
    printf "timed steps:              %d on %d MPI ranks\n", nsteps, procs
    printf "wall seconds (timed run): %s  (LIGGGHTS \"Loop time\" of the second run)\n", t
    printf "particle-steps per second: %.4g\n", natoms * nsteps / t
    printf "memory per particle:      %.0f bytes  (\"Memory usage per processor\" %s MiB of the\n", \
           mem * 1048576 * np / natoms, mem
    printf "                          timed run x %d ranks / particles; LIGGGHTS own estimate)\n", np
    printf "end state (step %s):      KE translational %s J, rotational %s J, max |v| %s m/s\n", \
           f[col["Step"]], ke, rke, f[col["vmax"]]
    printf "bed extent of centres:    x [%s, %s]  y [%s, %s]  z [%s, %s] m\n", \
           f[col["lo[1]"]], f[col["hi[1]"]], f[col["lo[2]"]], f[col["hi[2]"]], \
           f[col["lo[3]"]], f[col["hi[3]"]]
    printf "lost atoms:               %d (lost-atom warnings: %d)\n", n0 - natoms, lost_warn + 0
  }' log.liggghts
natoms="$(awk '/^Loop time of/ { n = $12 } END { print n }' log.liggghts)"
awk -v natoms="$natoms" '/rank_maxrss_kb/ { s += $2; n++ } END { if (n) printf \
  "peak RSS:                 %.0f MiB over %d ranks = %.0f bytes per particle (whole processes:\n                          MPI, code, buffers; an upper bound)\n", \
  s / 1024, n, s * 1024 / natoms }' stderr.txt
