dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
generate:
  - lattice: {kind: cubic, spacing: 0.003, counts: [3, 3], origin: [0.01, 0.01]}
    particle: {radius: 0.001, mass: 1.0e-5}
    velocity: {uniform: [0.1, -0.1], seed: 2}
