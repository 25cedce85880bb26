#!/usr/bin/env bash
# README command 2: install what is missing, build everything with warnings as errors, run
# every test (ctest). Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build-test -DCMAKE_BUILD_TYPE=Release -DTILTH_WERROR=ON
cmake --build build-test -j"$(nproc)"
cd build-test
ctest --output-on-failure -j"$(nproc)"
