#!/bin/bash
# fracdem installed into a fresh prefix (cmake --install), then a program outside the tree built
# against it twice, with CMake's find_package(fracdem) and with pkg-config, and run; the installed
# CLI runs a scenario, and so does the installed Python module with only the prefix on its path.
# Run by ctest: test_install.sh BUILD_DIR SOURCE_DIR PYTHON (ON: the module was built, and must be installed)
set -euo pipefail
build=$1 root=$2 python=${3:-OFF}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
inc=include/fracdem
for f in bin/fracdem $inc/simulation.hpp $inc/version.hpp; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
lib=$(find "$prefix" -name libfracdem.a | head -1)
[ -n "$lib" ] || { echo "FAIL: libfracdem.a not installed"; exit 1; }
example=$root/examples/api_example.cpp
expect() {  # what the example prints when it ran
  grep -q "contacts begun" "$1" || { echo "FAIL: $2 printed:"; cat "$1"; exit 1; }
}
# CMake
cmake -S "$root/tests/install" -B "$tmp/cmake" -DCMAKE_PREFIX_PATH="$prefix" -DFRACDEM_EXAMPLE="$example" \
  > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/cmake" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
"$tmp/cmake/user" > "$tmp/cmake.out"
expect "$tmp/cmake.out" "the CMake-built program"
# pkg-config
pc=$(dirname "$(find "$prefix" -name fracdem.pc | head -1)")
flags=$(PKG_CONFIG_PATH=$pc pkg-config --cflags --libs fracdem)
# shellcheck disable=SC2086
g++ "$example" -o "$tmp/pc_user" $flags
"$tmp/pc_user" > "$tmp/pc.out"
expect "$tmp/pc.out" "the pkg-config-built program"
# the installed CLI
"$prefix/bin/fracdem" run "$root/tests/scenarios/cohesive2d.yaml" -o "$tmp/out" --quiet
[ -s "$tmp/out/summary.json" ] || { echo "FAIL: the installed fracdem wrote no summary.json"; exit 1; }
# the Python module, with only the prefix on Python's path, from outside the tree
site=$prefix/lib/python3/dist-packages
if [ "$python" = ON ]; then
  [ -f "$site/fracdem/__init__.py" ] && ls "$site"/fracdem/_core.*.so > /dev/null 2>&1 ||
    { echo "FAIL: the Python module was built but not installed into $site"; exit 1; }
  (cd "$tmp" && PYTHONPATH=$site /usr/bin/python3 -c "
import fracdem, sys
assert fracdem.__file__.startswith('$site'), fracdem.__file__
sim = fracdem.Simulation('$root/tests/scenarios/cohesive2d.yaml')
sim.run(until=0.002)
assert sim.steps == 1000 and len(sim.positions) == 60
print('python', fracdem.__version__, 'ran', sim.steps, 'steps')") > "$tmp/py.out" ||
    { echo "FAIL: the installed Python module"; cat "$tmp/py.out"; exit 1; }
  grep -q "ran 1000 steps" "$tmp/py.out" || { echo "FAIL: the installed Python module printed:"; cat "$tmp/py.out"; exit 1; }
fi
echo "installed into a fresh prefix: a program outside the tree built with find_package(fracdem) and with" \
  "pkg-config ($(PKG_CONFIG_PATH=$pc pkg-config --modversion fracdem)) ran; the installed CLI ran a scenario" \
  "$( [ "$python" = ON ] && echo "and so did the installed Python module")"
