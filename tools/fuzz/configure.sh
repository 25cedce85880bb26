#!/usr/bin/env bash
# Configures build-fuzz/: clang, ASan + UBSan and libFuzzer coverage over every tilth library,
# with the tests (tools/sanitize/unit_tests.sh builds them; tools/fuzz/run.sh only the
# harnesses and the program). Shared so that both scripts keep one build of the libraries.
set -euo pipefail
cd "$(dirname "$0")/../.."
# Why -O1 with line tables: half the build time of -O2 -g, and crash traces keep their lines.
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DTILTH_FUZZ=ON \
  -DTILTH_BUILD_TESTS=ON -DTILTH_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS=-Wno-pass-failed > /dev/null
