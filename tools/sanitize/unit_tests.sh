#!/usr/bin/env bash
# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer (clang, -O1): built in
# build-fuzz/, whose libraries tools/fuzz/run.sh has already built sanitized, and run by
# ctest. Built and run: the test programs in `targets`, the engine's, the machine's and the
# readers' unit tests (particles, contacts, neighbour lists, bonds, clumps, liquid, meshes,
# Bullet joints, bed files, checkpoints' fingerprint, CSV and JSON, study files, the mixing
# index and the photo index on its images) and the bad-input cases (the sanitized program
# on each malformed input); checkpoints' state reader is fuzz_checkpoint's. Left out, to
# keep the test command well under 30 minutes (the Release ctest runs them): the
# coupled-scene, rendering, report, study-runner and resume programs, the library's install
# and Python tests (the shared library is not built here), and, among the tests
# built, those in `heavy` (over 2 s each in Release, or over 14 s here).
# Any sanitizer report fails its test (leaks inside OSMesa are suppressed: lsan.supp says
# why). Prints the ctest summary; exits non-zero when a test fails.
#   bash tools/sanitize/unit_tests.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
bash tools/fuzz/configure.sh
targets=(core_units_test core_byte_io_test post_test study_test dem_test dem_mesh_test metrics_test photo_test
  mbd_joints_test mbd_primitives_test mbd_fourbar_test couple_checkpoint_test bed_file_test
  app_bad_input_test tilth)
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}" > /dev/null
# Programs not in `targets` show as NAME_NOT_BUILT; the tests that are not GoogleTest
# programs (scene checks, the browser report, meshgen's files, the resume program) by name.
heavy='_NOT_BUILT$|^api\.|^python\.|^scene_check\.|^report\.in_browser$|^meshgen_committed_files_match$|^app_resume_test$'
heavy+='|^(M1Unit|DemRepose)\.|^Factory\.(CrankAngle|ClumpStream)|^Strew\.BondedStubble'
heavy+='|^(Liquid|ClumpMotion)\.ResultsDoNotDependOnTheThreadCount|^StudyRunner\.|^DemBed\.SettledM1Soil'
# And the eight that take over 14 s each here (245 s of the 395 s this ctest took): long runs
# of code the lighter tests of their families run too (11 ClumpMotion, 7 Liquid, 5 Factory,
# 5 BondTimeStep tests in all).
heavy+='|^ClumpMotion\.(ClumpGasConservesMomentum|ElasticFrictionlessClumpsKeepTheirEnergy)'
heavy+='|^BondTimeStep\.LanczosEqualsTheDenseLargestEigenvalue$|^Liquid\.(LongMixingRun|ClumpsSoakUpLiquid)'
heavy+='|^Factory\.(NozzleDropletsLeaveInsideTheirCone|StreamByMassKeepsItsAccount|StreamMakesRateTimesDuration)'
cd build-fuzz
# Two tests at once on two cores: OpenMP threads that wait without spinning (tools/test.sh).
export OMP_WAIT_POLICY=passive
# halt_on_error: a UB report fails the test instead of scrolling past.
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/../tools/sanitize/lsan.supp \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest -j"$(nproc)" --timeout 600 -E "$heavy" --output-on-failure
