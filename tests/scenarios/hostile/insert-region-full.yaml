dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0], upper: [0.05, 0.05]}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
insert:
  - region: {lower: [0.0, 0.0], upper: [0.0042, 0.0042]}
    particle: {radius: 0.001, mass: 1.0e-5}
    rate: 1000.0
    count: 5
generate:
  - lattice: {kind: cubic, spacing: 0.002, counts: [3, 3], origin: [0.001, 0.001]}
    particle: {radius: 0.001, mass: 1.0e-5}
