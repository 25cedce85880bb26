#!/usr/bin/env bash
# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer (clang, -O1): built in
# build-fuzz/, whose libraries tools/fuzz/run.sh has already built sanitized, and run by
# ctest. Left out, because the Release ctest runs them and under the sanitizers they would
# take most of an hour: the tests that run committed scenes whole or the program for long
# (scene checks, the signal tests, the M1 unit resume tests, the report in a browser,
# meshgen) and the long physics tests listed in `heavy` (over 2 s each in Release). The
# bad-input cases and the bed and bonded-beam resume tests do run: the sanitized program on
# each malformed input, and through a checkpoint and back. Any sanitizer report fails its
# test (leaks inside OSMesa are suppressed: lsan.supp says why). Prints the ctest summary;
# exits non-zero when a test fails.
#   bash tools/sanitize/unit_tests.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
bash tools/fuzz/configure.sh
cmake --build build-fuzz -j"$(nproc)" > /dev/null
heavy='^scene_check\.|^report\.in_browser$|^meshgen|^(Signals|M1Unit|ResumeBed|ResumeBonded|RenderCommand)\.'
heavy+='|^(TineCoupling|CoarseGrain|DemRepose|Wheel|Extremes)\.'
heavy+='|^Coupling\.(SledDraft|BlockResting)|^Strew\.BondedStubble|^Factory\.(CrankAngle|ClumpStream)'
heavy+='|^(Liquid|ClumpMotion)\.ResultsDoNotDependOnTheThreadCount|^StudyRunner\.|^M2Soil\.BondedBlock'
heavy+='|^DemBed\.SettledM1Soil|^Paraview\.'
cd build-fuzz
# halt_on_error: a UB report fails the test instead of scrolling past.
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/../tools/sanitize/lsan.supp \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest -j"$(nproc)" --timeout 600 -E "$heavy" --output-on-failure
