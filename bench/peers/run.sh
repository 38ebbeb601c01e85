#!/bin/bash
# fracdem beside LAMMPS and LIGGGHTS on the same granular problems (docs/performance.md):
#   gas  dense frictionless Hookean gas in a periodic cube (lammps_gas.in, liggghts_gas.in)
#   bed  spheres falling onto a floor under gravity, periodic in x and y (lammps_bed.in, ...)
# at N = n^3 for n in SIZES, every code single-threaded and pinned to one CPU, the runs of one
# case interleaved code by code so that the machine's drift hits all alike; the best of REPS runs
# (particle-steps per second of the stepping loop: LAMMPS's and LIGGGHTS's 'Loop time', fracdem's
# summary.json) and the peak memory of each run (/usr/bin/time). Then the same gas with the
# fractional law (a = 0.05, fast history) at n = 22 and 46, both problems on two threads at n = 46,
# fracdem and LAMMPS at n = BIG against n = 22 over the same BIG_STEPS steps, and both problems
# with friction (mu = 0.5) beside LAMMPS's gran/hooke/history. The table ends with the targets of
# docs/performance.md, each measured and marked met or not. Installs lammps and liggghts from Debian when they are missing (as root or via sudo).
#
#   bench/peers/run.sh                          (all of it; REPS=3)
#   REPS=1 SIZES="10 22" PROBLEMS=gas bench/peers/run.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
fracdem=${FRACDEM:-$root/build/bin/fracdem}
REPS=${REPS:-3}
SIZES=${SIZES:-"10 22 46"}
PROBLEMS=${PROBLEMS:-"gas bed"}
BIG=${BIG:-100}
BIG_STEPS=${BIG_STEPS:-300}
EXTRAS=${EXTRAS:-1}
CPU=${CPU:-0}
export OMP_NUM_THREADS=1

if ! command -v lmp >/dev/null || ! command -v liggghts >/dev/null; then
  echo "bench/peers: installing lammps and liggghts (Debian packages)" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq lammps liggghts >/dev/null
fi
[ -x "$fracdem" ] || { echo "bench/peers: no $fracdem (make build first)" >&2; exit 1; }
PIN=""
if command -v taskset >/dev/null && taskset -c "$CPU" true 2>/dev/null; then PIN="taskset -c $CPU"; fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rows="$tmp/rows.csv"
echo "code,problem,n,steps,threads,variant,psps,peak_kb" > "$rows"

steps_for() { case $1 in 10) echo 50000 ;; 22) echo 6000 ;; 46) echo 1500 ;; *) echo 200 ;; esac; }

# one run: prints "particle-steps/s peak-KB"
peer() {  # code problem n steps [extra -var arguments]
  local exe vars
  case $1 in lammps) exe="lmp" ;; liggghts) exe="liggghts -st" ;; esac
  case $2 in gas) vars="-var n $3" ;; bed) vars="-var nx $3 -var ny $3 -var nz $3" ;; esac
  vars="$vars ${5:-}"
  # shellcheck disable=SC2086
  (cd "$here" && $PIN /usr/bin/time -f "%M" -o "$tmp/mem" $exe -log none -in "${1}_${2}.in" $vars -var nsteps "$4") \
      > "$tmp/peer.out" 2>&1 || { echo "bench/peers: $1 $2 n=$3 failed" >&2; tail "$tmp/peer.out" >&2; exit 1; }
  /usr/bin/python3 - "$tmp/peer.out" "$(tail -n1 "$tmp/mem")" <<'PY'
import re, sys
t = open(sys.argv[1]).read()
m = re.search(r'^Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms', t, re.M)
print(int(m[2]) * int(m[3]) / float(m[1]), sys.argv[2])
PY
}
ours() {  # problem n steps threads [--alpha A]
  local p=$1 n=$2 s=$3 t=$4; shift 4
  /usr/bin/python3 "$here/scenario.py" "$p" "$n" "$s" "$@" > "$tmp/sc.yaml"
  local pin=$PIN
  [ "$t" -gt 1 ] && pin=""
  $pin /usr/bin/time -f "%M" -o "$tmp/mem" "$fracdem" run "$tmp/sc.yaml" -o "$tmp/out" --quiet --threads "$t" \
      || { echo "bench/peers: fracdem $p n=$n failed" >&2; exit 1; }
  /usr/bin/python3 -c "import json,sys;print(json.load(open('$tmp/out/summary.json'))['particle_steps_per_second'], sys.argv[1])" \
      "$(tail -n1 "$tmp/mem")"
}
record() { echo "$1,$2,$3,$4,$5,$6,$7" | tr ' ' ',' >> "$rows"; }

echo "# $(lmp -h | sed -n 's/.*Large-scale Atomic\/Molecular Massively Parallel Simulator - //p' | head -1 | sed 's/^/LAMMPS /') | $(liggghts -log none -h 2>&1 | grep -m1 -o 'LIGGGHTS-PUBLIC [0-9.]*' || true) | pin '${PIN:-none}' | reps $REPS" >&2
for rep in $(seq "$REPS"); do
  for n in $SIZES; do
    s=$(steps_for "$n")
    for p in $PROBLEMS; do
      echo "#  rep $rep $p n=$n ($s steps)" >&2
      record fracdem "$p" "$n" "$s" 1 hooke "$(ours "$p" "$n" "$s" 1)"
      record lammps "$p" "$n" "$s" 1 hooke "$(peer lammps "$p" "$n" "$s")"
      record liggghts "$p" "$n" "$s" 1 hooke "$(peer liggghts "$p" "$n" "$s")"
    done
  done
  if [ "$EXTRAS" = 1 ]; then
    echo "#  rep $rep the fractional gas, two threads, n=$BIG beside LAMMPS" >&2
    record fracdem gas 22 6000 1 fractional "$(ours gas 22 6000 1 --alpha 0.05)"
    record fracdem gas 46 1500 1 fractional "$(ours gas 46 1500 1 --alpha 0.05)"
    for p in gas bed; do
      record fracdem "$p" 46 1500 1 hooke "$(ours "$p" 46 1500 1)"
      record fracdem "$p" 46 1500 2 hooke "$(ours "$p" 46 1500 2)"
    done
    record fracdem gas 22 "$BIG_STEPS" 1 big-baseline "$(ours gas 22 "$BIG_STEPS" 1)"
    record lammps gas 22 "$BIG_STEPS" 1 big-baseline "$(peer lammps gas 22 "$BIG_STEPS")"
    record fracdem gas "$BIG" "$BIG_STEPS" 1 big "$(ours gas "$BIG" "$BIG_STEPS" 1)"
    record lammps gas "$BIG" "$BIG_STEPS" 1 big "$(peer lammps gas "$BIG" "$BIG_STEPS")"
    echo "#  rep $rep friction mu = 0.5: fracdem and LAMMPS gran/hooke/history, n=22" >&2
    for p in gas bed; do
      record fracdem "$p" 22 6000 1 friction "$(ours "$p" 22 6000 1 --friction 0.5)"
      record lammps "$p" 22 6000 1 friction "$(peer lammps "$p" 22 6000 "-var pair gran/hooke/history -var kt NULL -var mu 0.5")"
    done
  fi
done
/usr/bin/python3 "$here/table.py" "$rows"
