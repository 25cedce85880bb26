#!/usr/bin/env bash
# cmake --install into a fresh prefix, then an outside project (tests/api/outside) finds
# tilth with find_package, builds against the installed headers and libtilth.so, and runs.
# Also: no installed header includes Bullet, yaml-cpp, Eigen or src/ (the API hides them).
# With PYTHON given: the installed module imports from PREFIX/lib/pythonX.Y/dist-packages
# and finds the installed libtilth.so (its RPATH).
#   install_test.sh BUILD_DIR OUTSIDE_SOURCE TILTH_SOURCE [PYTHON]
set -euo pipefail
build=$1 outside=$2 source=$3 python=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/include/tilth/tilth.h"
test -f "$work/prefix/lib/cmake/tilth/tilthConfig.cmake"
if grep -rnE '#include [<"](btBullet|Bullet|LinearMath|yaml-cpp|Eigen|core/|dem/|couple/|model/|scene/|mbd/)' \
    "$work/prefix/include/tilth"; then
  echo "install_test: an installed header includes a private or third-party header" >&2
  exit 1
fi
cmake -S "$outside" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
out=$("$work/build/outside" "$source/scenes/m1_fourbar.yaml" "$source/tests/app/bad_input/bad_unit.yaml")
echo "$out"
# 180 r/min = 18.85 rad/s, held by the drive.
echo "$out" | grep -qE 'crank 18\.8[0-9]* rad/s'
echo "$out" | grep -qE 'refused at .*bad_unit.yaml:[1-9][0-9]*:[1-9][0-9]*'
if [ -n "$python" ]; then
  site=$(echo "$work"/prefix/lib/python3*/dist-packages)
  PYTHONPATH=$site "$python" -c 'import tilth, sys; print("import tilth", tilth.__version__, "from", tilth.__file__)' |
    grep -q "from $site/"
fi
echo "install_test: ok"
