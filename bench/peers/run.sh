#!/bin/bash
# fracdem against LAMMPS on the peers' gas problem, side by side in one run (same machine, same
# moment), single-threaded. Needs build/bin/fracdem; runs LAMMPS too when `lmp` is installed
# (apt-get install lammps). Prints particle-steps/s of each and their ratio.
#   bench/peers/run.sh            (n = 10 22; REPS=3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
peers=${PEERS:-$root/../shared/peers}
SIZES=${SIZES:-"10 22"}
REPS=${REPS:-3}
tmp=$(mktemp -d)
steps_for() { case $1 in 10) echo 50000 ;; 22) echo 6000 ;; 46) echo 1500 ;; *) echo 2000 ;; esac; }
printf "%-8s %8s %7s %14s %14s %8s\n" problem N steps fracdem lammps ratio
for n in $SIZES; do
  steps=$(steps_for "$n")
  /usr/bin/python3 "$here/gas.py" "$n" "$steps" > "$tmp/gas.yaml"
  best_f=0; best_l=0
  for r in $(seq "$REPS"); do
    "$root/build/bin/fracdem" run "$tmp/gas.yaml" -o "$tmp/out" --quiet
    f=$(/usr/bin/python3 -c "import json;print(json.load(open('$tmp/out/summary.json'))['particle_steps_per_second'])")
    best_f=$(/usr/bin/python3 -c "print(max($best_f, $f))")
    if command -v lmp >/dev/null && [ -f "$peers/lammps_gas.in" ]; then
      (cd "$peers" && OMP_NUM_THREADS=1 lmp -log none -in lammps_gas.in -var n "$n" -var nsteps "$steps" > "$tmp/lmp.out" 2>&1)
      l=$(/usr/bin/python3 -c "
import re; t=open('$tmp/lmp.out').read(); m=re.search(r'Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms', t)
print(int(m[2])*int(m[3])/float(m[1]))")
      best_l=$(/usr/bin/python3 -c "print(max($best_l, $l))")
    fi
  done
  ratio=$(/usr/bin/python3 -c "print(f'{$best_f/$best_l:.2f}' if $best_l else '-')")
  printf "%-8s %8d %7d %14.4g %14.4g %8s\n" gas $((n*n*n)) "$steps" "$best_f" "$best_l" "$ratio"
done
rm -rf "$tmp"
