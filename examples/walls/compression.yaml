# A triaxial-style compression: a packing of 810 spheres in a box whose four side walls are servo
# controlled to hold a confining force (1.8 N: 2 kPa on the 30 x 30 mm faces they start with),
# the top wall still while the packing settles, then moving down at 20 mm/s from 0.15 s (reached
# by 0.17 s): walls.csv gives the axial stress against the axial strain (plot.py draws it).
name: compression
dimension: 3
time: {end: 0.6, step: 4.0e-6}
gravity: [0.0, 0.0, -9.81]
domain: {lower: [-0.03, -0.03, -0.01], upper: [0.03, 0.03, 0.08]}
contact: {law: spring-dashpot, contact_time: 2.0e-4, restitution: 0.5, friction: 0.5}
walls:
  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}
  - name: top
    point: [0.0, 0.0, 0.0335]
    normal: [0.0, 0.0, -1.0]
    velocity: {times: [0.15, 0.17], values: [[0.0, 0.0, 0.0], [0.0, 0.0, -0.02]]}
  - {name: left, point: [-0.015, 0.0, 0.0], normal: [1.0, 0.0, 0.0], servo: {force: 1.8, gain: 0.02, max_speed: 0.05}}
  - {name: right, point: [0.015, 0.0, 0.0], normal: [-1.0, 0.0, 0.0], servo: {force: 1.8, gain: 0.02, max_speed: 0.05}}
  - {name: back, point: [0.0, -0.015, 0.0], normal: [0.0, 1.0, 0.0], servo: {force: 1.8, gain: 0.02, max_speed: 0.05}}
  - {name: front, point: [0.0, 0.015, 0.0], normal: [0.0, -1.0, 0.0], servo: {force: 1.8, gain: 0.02, max_speed: 0.05}}
generate:
  - lattice: {kind: cubic, spacing: 0.0031, counts: [9, 9, 10], origin: [-0.0124, -0.0124, 0.0016]}
    particle: {radius: 0.0015, mass: 3.5e-5}
    velocity: {uniform: [-0.05, 0.05], seed: 2}
output: {every: 0.005, formats: [csv]}
