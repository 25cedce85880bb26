#!/usr/bin/env bash
# The scenes check: runs committed scenes and fails if any exits non-zero, so that no scene
# breaks unseen (issue 21). Each run writes to OUT_ROOT/NAME; beds are prepared into the
# scenes' own bed.file (out/beds) when missing, as a user's first run would.
#
#   tools/check_scenes.sh [--tilth PATH] [--short STEPS] [--out DIR] [SCENE ...]
#
#   --tilth PATH   the tilth program (default build/tilth)
#   --short STEPS  stop each scene after STEPS base steps (DEM steps with a bed) instead of
#                  its time.end: catches a scene that no longer loads or blows up early
#                  (CI runs every scene this way, as the ctest tests scene_check.NAME).
#                  A bed the scene prepares and saves is then prepared with each settling
#                  stage cut to STEPS/3 run steps' time, into OUT_ROOT/NAME.tbed (the scene's own
#                  saved bed is left alone): the fill, the density adjustment, the strews
#                  and the bonds all run, but not the minutes of settling a full bed takes
#   --out DIR      output root (default out/check_scenes)
#   SCENE ...      scenes to run (default: scenes/*.yaml and scenes/bench/*.yaml)
#
# Prints one line per scene (exit code, wall time, warnings) and a summary; exits 1 if any
# scene failed. The full check (no --short) takes hours (docs/scenes-check.md has the last
# one's times).
#
# A scene that exists to show a refusal says so in a line of its own,
#   # check_scenes: expect exit N (why)
# and the full check then wants exactly exit N (exit 0 fails too: the scene has changed and
# its comment with it must). The short check wants exit 0 from every scene.
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tilth="$repo/build/tilth"
short=""
out_root="$repo/out/check_scenes"
scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --tilth) tilth="$(realpath "$2")"; shift 2 ;;
    --short) short="$2"; shift 2 ;;
    --out) out_root="$(realpath -m "$2")"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) scenes+=("$(realpath "$1")"); shift ;;
  esac
done
if [ ${#scenes[@]} -eq 0 ]; then
  for s in "$repo"/scenes/*.yaml "$repo"/scenes/bench/*.yaml; do scenes+=("$s"); done
fi
if [ ! -x "$tilth" ]; then
  echo "check_scenes: no tilth program at $tilth (build it, or pass --tilth PATH)" >&2
  exit 2
fi
mkdir -p "$out_root"

failed=0
printf '%-28s %5s %9s %9s  %s\n' scene exit "end s" "wall s" "warnings"
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .yaml)"
  out="$out_root/$name"
  rm -rf "$out"
  args=(run "$scene" --out "$out")
  end="time.end"
  if [ -n "$short" ]; then
    # The base step from tilth check ("... 6000 steps of 0.00025 s ...").
    info="$("$tilth" check "$scene" 2>/dev/null)"
    dt="$(sed -n 's/^time .* steps of \([0-9.e+-]*\) s.*/\1/p' <<<"$info" | head -n1)"
    if [ -z "$dt" ]; then
      printf '%-28s %5s  %s\n' "$name" "2" "tilth check failed:"
      "$tilth" check "$scene" 2>&1 | tail -n 3 | sed 's/^/    /'
      failed=$((failed + 1))
      continue
    fi
    end="$(awk -v n="$short" -v dt="$dt" 'BEGIN { printf "%.9g", n * dt }')"
    args+=(--end "$end")
    # The full M1 bin settles for minutes on a clean clone (CI): a saved bed's settling is
    # cut short, prepared aside so that no later run takes it for the settled one.
    if grep -q '^  fill ' <<<"$info" && grep -q '^  file    ' <<<"$info" &&
      ! grep -q '^  file    none' <<<"$info"; then
      settle="$(awk -v n="$short" -v dt="$dt" 'BEGIN { printf "%.9g", (n / 3) * dt }')"
      args+=(--set "bed.fill.settle.max_time=${settle}s" --set "bed.file=$out_root/$name.tbed")
    fi
  fi
  start=$(date +%s.%N)
  "$tilth" "${args[@]}" >"$out_root/$name.log" 2>&1
  rc=$?
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  warnings=$(grep -c '^tilth: warning:' "$out_root/$name.log")
  printf '%-28s %5s %9s %9s  %s\n' "$name" "$rc" "$end" "$wall" "$warnings"
  expect=0
  if [ -z "$short" ]; then
    declared="$(sed -n 's/^# check_scenes: expect exit \([0-9]*\).*/\1/p' "$scene" | head -n1)"
    [ -n "$declared" ] && expect="$declared"
  fi
  if [ "$rc" -ne "$expect" ]; then
    failed=$((failed + 1))
    [ "$expect" -ne 0 ] && echo "    expected exit $expect (declared in the scene), got $rc"
    grep -m1 -E 'error:|numerical failure' "$out_root/$name.log" | cut -c1-400 | sed 's/^/    /'
  elif [ "$expect" -ne 0 ]; then
    echo "    refused as the scene declares:"
    grep -m1 -E 'error:|numerical failure' "$out_root/$name.log" | cut -c1-400 | sed 's/^/    /'
  fi
done
echo "check_scenes: ${#scenes[@]} scenes, $failed failed (outputs and logs in $out_root)"
[ "$failed" -eq 0 ]
