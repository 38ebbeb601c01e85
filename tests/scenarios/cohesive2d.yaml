# Resume, kill and VTK tests: clusters with fast fractional histories, neighbour lists in use.
name: cohesive2d
dimension: 2
time: {end: 0.03, step: 2.0e-6}
gravity: [0.0, -9.81]
contact: {law: fractional, alpha: 0.5, contact_time: 1.0e-4, restitution: 0.9, history: fast}
neighbor: {method: verlet-list}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.04, 0.0], normal: [-1.0, 0.0]}
generate:
  - lattice: {kind: hexagonal, spacing: 0.0032, counts: [10, 6], origin: [0.004, 0.003]}
    particle: {radius: 0.0014, mass: 1.35e-5}
    velocity: {uniform: [-0.2, 0.2], seed: 11}
output: {every: 1.0e-3, formats: [csv, vtk], checkpoint_every: 0.01}
