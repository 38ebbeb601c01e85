#!/usr/bin/python3
"""The peers' 'gas' problem (../shared/peers/lammps_gas.in) as a fracdem scenario: N = n^3 spheres
of d = 2.8 mm, m = 1.35e-5 kg on a simple-cubic lattice of spacing d in a periodic cube, velocities
uniform in [-0.1, 0.1] m/s, normal-only spring-dashpot k = 6669 N/m, c = m_eff gamma_n = 0.01422
N s/m (gamma_n = 2107 1/s), step 2e-6 s, velocity Verlet, Verlet list with skin 0.1 d.

    gas.py N_PER_SIDE STEPS > gas.yaml
"""
import sys

n, steps = int(sys.argv[1]), int(sys.argv[2])
d = 0.0028
print(f"""name: gas-n{n}
dimension: 3
time: {{end: {steps * 2.0e-6!r}, step: 2.0e-6}}
contact: {{law: spring-dashpot, stiffness: 6669.0, damping: {0.5 * 1.35e-5 * 2107.0!r}}}
neighbor: {{method: verlet-list, skin: {0.1 * d!r}}}
domain: {{lower: [0.0, 0.0, 0.0], upper: [{n * d!r}, {n * d!r}, {n * d!r}], periodic: [true, true, true]}}
generate:
  - lattice: {{kind: cubic, spacing: {d!r}, counts: [{n}, {n}, {n}], origin: [{d / 2!r}, {d / 2!r}, {d / 2!r}]}}
    particle: {{radius: {d / 2!r}, mass: 1.35e-5}}
    velocity: {{uniform: [-0.1, 0.1], seed: 4928459}}
output: {{every: {steps * 2.0e-6!r}, formats: []}}""")
