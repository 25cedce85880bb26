#!/usr/bin/env bash
# Installs the Debian 12 packages tilth needs to build and test, only those missing
# (gnuplot-nox draws the plots of tilth study; libboost-dev gives it Boost.Math).
# Called by both README commands; safe to run again (does nothing when all are there).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libbullet-extras-dev
  libeigen3-dev libassimp-dev
  liburdfdom-dev liburdfdom-headers-dev
  libosmesa6-dev libpng-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libbenchmark-dev
  gnuplot-nox libboost-dev
  # tilth photo-index: OpenCV's core, image processing and image files only (not the
  # whole libopencv-dev: 49 packages more, Qt and the DNN modules among them).
  libopencv-imgproc-dev libopencv-imgcodecs-dev
  # The tests read tilth's ParaView files with ParaView itself (pvpython, headless under
  # Xvfb) and open its reports in headless Chromium.
  python3-paraview python3-numpy xvfb xauth chromium python3-pil fonts-dejavu-core
  # The Python module (import tilth: pybind11, the headers of Debian's Python) and its
  # tests (pytest; NumPy is above). tools/examples also wants python3-matplotlib:
  # bash tools/setup.sh python3-matplotlib
  pybind11-dev python3-dev python3-pytest
  # The fuzz smoke run: clang with libFuzzer and the sanitizers (tools/fuzz/run.sh).
  clang libclang-rt-14-dev
)
# Extra packages a caller asks for (the benchmark adds liggghts).
packages+=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "tools/setup.sh: installing ${missing[*]}"
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -q
$sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
