# Friction, rolling resistance and spin through the command line: discs with one given spin fall
# into a box and pile up (resume, VTK read-back and energy balance of a frictional run; contact
# forces, force chains and the packing's stress).
name: friction2d
dimension: 2
time: {end: 0.02, step: 2.0e-6}
gravity: [0.0, -9.81]
domain: {lower: [0.0, 0.0], upper: [0.04, 0.05]}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.6, friction: 0.5, rolling_friction: 0.05}
interactions:
  - {between: [default, floor], friction: 0.8}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.04, 0.0], normal: [-1.0, 0.0]}
particles:
  - {radius: 0.002, mass: 3.0e-5, position: [0.02, 0.03], velocity: [0.3, -0.2], angular_velocity: 150.0}
generate:
  - lattice: {kind: hexagonal, spacing: 0.0032, counts: [10, 6], origin: [0.004, 0.003]}
    particle: {radius: 0.0014, mass: 1.35e-5}
    velocity: {uniform: [-0.3, 0.3], seed: 5}
output: {every: 1.0e-3, formats: [csv, vtk, forces], checkpoint_every: 0.01}
