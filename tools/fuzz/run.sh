#!/usr/bin/env bash
# Builds the fuzz harnesses (clang, ASan + UBSan, libFuzzer) in build-fuzz/ and runs each
# on the committed corpus (tools/fuzz/corpus/TARGET) plus seeds from the repository: the
# scenes, studies and bad-input suite, the URDF models, the STL meshes, a bed file.
#   bash tools/fuzz/run.sh RUNS [TARGET ...]    e.g. RUNS=100000 for the long runs
# New inputs that add coverage go to build-fuzz/corpus/TARGET (merge them into the committed
# corpus with -merge=1 when they matter); a crash stops with its input in build-fuzz/ and
# the whole output in build-fuzz/fuzz_TARGET.log.
# Exits non-zero when any harness finds a crash.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-2000}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene units urdf stl bed study checkpoint)

bash tools/fuzz/configure.sh
cmake --build build-fuzz -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") tilth > /dev/null

seeds=build-fuzz/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{scene,units,urdf,stl,bed,study,checkpoint}
cp scenes/*.yaml tests/app/bad_input/*.yaml "$seeds/scene/"
cp scenes/studies/*.yaml "$seeds/study/"
find models -name '*.urdf' -exec cp {} "$seeds/urdf/" \;
cp tests/app/bad_input/*.urdf "$seeds/urdf/"
find meshes -name '*.stl' -size -64k -exec cp {} "$seeds/stl/" \;
# Checkpoints of the small scene fuzz_checkpoint reads them against, less their framing
# (20 bytes of magic, version and size before the payload, the 8-byte checksum after it).
if printf '%s\n' "${targets[@]}" | grep -qx checkpoint; then
  ckp_run=build-fuzz/checkpoint_seed_run
  rm -rf "$ckp_run"
  ASAN_OPTIONS=detect_leaks=0 build-fuzz/tilth run tools/fuzz/checkpoint_scene.yaml \
    --out "$ckp_run" > /dev/null 2>&1
  for f in "$ckp_run"/checkpoints/*.tck; do
    size=$(stat -c %s "$f")
    tail -c +21 "$f" | head -c $((size - 28)) > "$seeds/checkpoint/$(basename "$f" .tck)"
  done
fi
# Quantities as scenes write them: every value with a digit or a $ after "key: ".
grep -ohE ':[[:space:]]+[^#{}\[]*[0-9$][^#{}\[,]*' scenes/*.yaml scenes/studies/*.yaml |
  sed -E 's/^:[[:space:]]+//; s/[[:space:]]+$//' | sort -u | head -300 |
  awk -v d="$seeds/units" '{ f = sprintf("%s/%03d", d, NR); printf "%s", $0 > f; close(f) }'

status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "tools/fuzz/corpus/$t"
  echo "== fuzz_$t: $runs runs"
  # Why -rss_limit_mb 4096: assimp and urdfdom allocate freely on odd input; a real leak or
  # blow-up still shows.
  log="build-fuzz/fuzz_$t.log"
  # halt_on_error: undefined behaviour is a crash (a report alone would scroll past).
  if (cd build-fuzz && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "./tools/fuzz/fuzz_$t" -runs="$runs" \
        -max_len=65536 -rss_limit_mb=4096 -print_final_stats=1 \
        "corpus/$t" "../tools/fuzz/corpus/$t" "seeds/$t" > "fuzz_$t.log" 2>&1); then
    grep -E "INITED|DONE|stat::(number_of_executed_units|new_units_added)" "$log"
  else
    status=1
    grep -E "INITED|ERROR|SUMMARY|Test unit written|not an InputError|escaped" "$log" || tail -n 20 "$log"
  fi
done
exit $status
