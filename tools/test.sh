#!/usr/bin/env bash
# README command 2: install what is missing, build everything with warnings as errors, run
# the fuzz smoke run and the unit tests under the sanitizers, then every test (ctest).
# Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
# Why passive: ctest runs two tests at once on two cores, and OpenMP's threads spinning at
# their barriers then take the cores from the other test (two tine-coupling tests at once:
# 42 s spinning, 13 s passive; the whole Release ctest 205 s against 176 s, 2026-12-18).
# A run of tilth alone keeps OpenMP's default.
export OMP_WAIT_POLICY=passive
bash tools/setup.sh
cmake -S . -B build-test -DCMAKE_BUILD_TYPE=Release -DTILTH_WERROR=ON
cmake --build build-test -j"$(nproc)"
# A fuzz smoke run: every input reader 2,000 times under ASan + UBSan, from the committed
# corpus (docs/reliability.md); fails on any crash. Before ctest, whose summary ends the output.
bash tools/fuzz/run.sh 2000
# The unit tests again under ASan + UBSan, in the fuzz build (tools/sanitize/unit_tests.sh
# says which are left out and why).
bash tools/sanitize/unit_tests.sh
cd build-test
ctest --output-on-failure -j"$(nproc)"
