# The Fig. 4 box (docs/paper.md) with hard spheres: the event-driven reference the fractional law is
# compared with. The same 225 particles, walls and initial state as fig4-a0.1.yaml and fig4-a0.7.yaml;
# every collision, with a wall too, has the restitution 0.9 the paper's contacts are given, and a
# collision within the contact time 1e-4 s of a particle's last one is elastic (the TC rule, which
# keeps a dense cluster from an inelastic collapse). The step is only how often frames can be written
# and partner lists are renewed: collisions happen at their exact times inside it.
name: fig4-event-driven
dimension: 2
time: {end: 6.0, step: 0.01}
integrator: event-driven
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}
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
output: {directory: out/paper/fig4-event-driven, every: 0.02, formats: [csv, vtk], checkpoint_every: 1.0}
