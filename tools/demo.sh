#!/usr/bin/env bash
# README command 1: install what is missing, build tilth (Release), run the default demo scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTILTH_BUILD_TESTS=OFF -DTILTH_BUILD_BENCH=OFF
cmake --build build -j"$(nproc)" --target tilth
scene=scenes/m1_unit_soil.yaml
./build/tilth run "$scene" --out out/demo
echo "demo: outputs of $scene are in $(pwd)/out/demo/ (log.csv, summary.json, frames/*.png)"
