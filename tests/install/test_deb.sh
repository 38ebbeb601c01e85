#!/bin/bash
# The Debian package (make package) installed with apt on this machine, used, and removed:
# the CLI runs a scenario, Debian's python3 imports the module from its own path and steps a run,
# a CMake project outside the tree finds fracdem with no hint; after removal not one of its files
# or directories is left. Needs root (CI runs it). test_deb.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) root=$(cd "$2" && pwd)
deb=$(ls -t "$build"/package/fracdem_*.deb | head -1)  # the newest: make package's
tmp=$(mktemp -d)
# a failure part way leaves the machine as it was: the package removed, if this script installed it
installed=0
cleanup() {
  if [ $installed -eq 1 ]; then apt-get -o DPkg::Lock::Timeout=300 remove -y -qq fracdem > /dev/null 2>&1; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
export DEBIAN_FRONTEND=noninteractive
if dpkg-query -W -f='${Status}' fracdem 2>/dev/null | grep -q "install ok installed"; then
  echo "FAIL: fracdem is already installed here; remove it first (apt-get remove fracdem)"; exit 1
fi
apt-get -o DPkg::Lock::Timeout=300 install -y -qq "$deb" > "$tmp/apt.log" 2>&1 || { cat "$tmp/apt.log"; exit 1; }
installed=1
dpkg -L fracdem | sort > "$tmp/files"
cd "$tmp"
/usr/bin/fracdem run "$root/tests/scenarios/cohesive2d.yaml" -o "$tmp/out" --quiet
[ -s "$tmp/out/summary.json" ] || { echo "FAIL: the packaged CLI wrote no summary.json"; exit 1; }
env -u PYTHONPATH /usr/bin/python3 -c "
import fracdem
assert fracdem.__file__.startswith('/usr/lib/python3/dist-packages/fracdem/'), fracdem.__file__
sim = fracdem.Simulation('$root/tests/scenarios/cohesive2d.yaml')
sim.run(until=0.002)
assert sim.steps == 1000
"
cmake -S "$root/tests/install" -B "$tmp/cmake" -DFRACDEM_EXAMPLE="$root/examples/api_example.cpp" > "$tmp/cmake.log" 2>&1 &&
  cmake --build "$tmp/cmake" >> "$tmp/cmake.log" 2>&1 || { cat "$tmp/cmake.log"; exit 1; }
"$tmp/cmake/user" | grep -q "contacts begun" || { echo "FAIL: the program built against the package"; exit 1; }
apt-get -o DPkg::Lock::Timeout=300 remove -y -qq fracdem > "$tmp/apt.log" 2>&1 || { cat "$tmp/apt.log"; exit 1; }
installed=0
left=0
while read -r f; do
  # its files, and its own directories (those with fracdem in their path; /usr/bin and the like stay)
  if { [ -e "$f" ] || [ -L "$f" ]; } && { [ ! -d "$f" ] || [[ "$f" == *fracdem* ]]; }; then
    echo "FAIL: left after removal: $f"; left=1
  fi
done < "$tmp/files"
[ $left -eq 0 ] || exit 1
echo "$(basename "$deb"): installed with apt ($(wc -l < "$tmp/files") paths), the CLI, the Python module and a" \
  "CMake project used it, and removal left nothing of it"
