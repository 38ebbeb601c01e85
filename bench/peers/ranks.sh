#!/bin/bash
# fracdem on 1 and 2 processes beside LAMMPS on 1 and 2 MPI ranks, the same problems (gas and bed
# of scenario.py, lammps_gas.in and lammps_bed.in) at N = 46^3 = 97336 over 1500 steps, runs
# interleaved code by code, REPS times: particle-steps per second of the stepping loop (LAMMPS's
# 'Loop time', fracdem's summary.json), the best and the spread. Then fracdem's communication
# against the subdomain's size: the gas on 2 processes at n = 22, 32 and 46 (bytes sent and
# seconds in exchanges per step, from summary.json). docs/scaling.md holds a run of it.
#
#   bench/peers/ranks.sh            (REPS=3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
fracdem=${FRACDEM:-$root/build/bin/fracdem}
REPS=${REPS:-3}
N=${N:-46}
STEPS=${STEPS:-1500}
export OMP_NUM_THREADS=1
# OpenMPI as root, and in containers without cross-memory attach
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none

command -v mpirun >/dev/null || { echo "bench/peers/ranks: no mpirun (make build installs OpenMPI)" >&2; exit 1; }
if ! command -v lmp >/dev/null; then
  echo "bench/peers/ranks: installing lammps (Debian package)" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq lammps >/dev/null
fi
[ -x "$fracdem" ] || { echo "bench/peers/ranks: no $fracdem (make build first)" >&2; exit 1; }
PIN=""
if command -v taskset >/dev/null && taskset -c 0 true 2>/dev/null; then PIN="taskset -c 0"; fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rows="$tmp/rows.csv"
echo "code,problem,n,steps,ranks,psps,comm_seconds,comm_bytes,splits" > "$rows"

launch() {  # ranks command...
  local np=$1; shift
  if [ "$np" = 1 ]; then $PIN "$@"; else mpirun -np "$np" --bind-to core "$@"; fi
}
lammps() {  # problem n steps ranks
  local vars
  case $1 in gas) vars="-var n $2" ;; bed) vars="-var nx $2 -var ny $2 -var nz $2" ;; esac
  # shellcheck disable=SC2086
  (cd "$here" && launch "$4" lmp -log none -in "lammps_$1.in" $vars -var nsteps "$3") > "$tmp/lmp.out" 2>&1 ||
    { echo "bench/peers/ranks: lammps $1 n=$2 on $4 failed" >&2; tail "$tmp/lmp.out" >&2; exit 1; }
  /usr/bin/python3 - "$tmp/lmp.out" <<'PY'
import re, sys
m = re.search(r'^Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms', open(sys.argv[1]).read(), re.M)
print(f"{int(m[2]) * int(m[3]) / float(m[1])},,,")
PY
}
ours() {  # problem n steps ranks
  /usr/bin/python3 "$here/scenario.py" "$1" "$2" "$3" > "$tmp/sc.yaml"
  launch "$4" "$fracdem" run "$tmp/sc.yaml" -o "$tmp/out" --quiet > "$tmp/ours.out" 2>&1 ||
    { echo "bench/peers/ranks: fracdem $1 n=$2 on $4 failed" >&2; tail "$tmp/ours.out" >&2; exit 1; }
  /usr/bin/python3 -c "
import json; s = json.load(open('$tmp/out/summary.json'))
print(s['particle_steps_per_second'], s['communication_seconds'], s['communication_bytes'], s['splits'], sep=',')"
}

echo "# fracdem and $(lmp -h | sed -n 's/.*Simulator - /LAMMPS /p' | head -1) on 1 and 2 processes, n = $N, $STEPS steps, reps $REPS" >&2
for rep in $(seq "$REPS"); do
  for p in gas bed; do
    echo "#  rep $rep $p" >&2
    for np in 1 2; do
      echo "fracdem,$p,$N,$STEPS,$np,$(ours "$p" "$N" "$STEPS" "$np")" >> "$rows"
      echo "lammps,$p,$N,$STEPS,$np,$(lammps "$p" "$N" "$STEPS" "$np")" >> "$rows"
    done
  done
done
# communication against the subdomain's size: the gas on 2 processes
for n in 22 32 46; do
  s=$((STEPS * 46 * 46 * 46 / (n * n * n)))
  echo "#  communication: gas n=$n ($s steps) on 2" >&2
  echo "fracdem,gas-comm,$n,$s,2,$(ours gas "$n" "$s" 2)" >> "$rows"
done
/usr/bin/python3 "$here/ranks_table.py" "$rows"
