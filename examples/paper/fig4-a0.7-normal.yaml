# The paper's Fig. 4 (docs/paper.md): many particles in a box with walls, a = 0.1 and a = 0.7 from the
# same initial state, to t = 6 s. The paper gives neither the count nor the box: here 225 equal
# particles (its Fig. 2 set: r = 1.4 mm, m = 1.35e-5 kg, k and c for a contact time of 1e-4 s and a
# restitution of 0.9) on a 6 mm lattice in a 10 cm box, velocities uniform in [-0.3, 0.3] m/s per
# axis, no gravity: a granular gas that cools. Here a = 0.7 under the normal overlap (D^a of the scalar
# overlap along the current normal), beside fig4-a0.7.yaml's vector overlap (the paper's eq. 5).
name: fig4-a0.7-normal
dimension: 2
time: {end: 6.0, step: 2.0e-6}
contact: {law: fractional, alpha: 0.7, contact_time: 1.0e-4, restitution: 0.9, history: fast, overlap: normal}
materials:
  grain: {density: 1175.0}
walls:
  - {name: bottom, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: top, point: [0.0, 0.1], normal: [0.0, -1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.1, 0.0], normal: [-1.0, 0.0]}
generate:
  - lattice: {kind: cubic, spacing: 0.006, counts: [15, 15], origin: [0.008, 0.008]}
    particle: {material: grain, radius: 0.0014, mass: 1.35e-5}
    velocity: {uniform: [-0.3, 0.3], seed: 2024}
output: {directory: out/paper/fig4-a0.7-normal, every: 0.02, formats: [csv, vtk], checkpoint_every: 1.0}
