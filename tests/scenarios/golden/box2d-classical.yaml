# Classical laws side by side: Hertz-Kuwabara-Kono grains on a Walton-Braun floor, RK4.
name: box2d-classical
dimension: 2
time: {end: 0.01, step: 2.0e-7}
integrator: rk4
gravity: [0.0, -9.81]
contact: {law: hertz, stiffness: 1.0e8, damping: 30.0}
interactions:
  - {between: [grain, floor], law: walton-braun, stiffness: 2.0e4, unloading_stiffness: 4.0e4}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
materials:
  grain: {density: 2500.0}
generate:
  - lattice: {kind: cubic, spacing: 0.0025, counts: [4, 3], origin: [0.002, 0.0012]}
    particle: {material: grain, radius: 0.001}
    velocity: {uniform: [-0.3, 0.3], seed: 5}
output: {every: 5.0e-4, formats: [csv]}
