dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
particles:
  - {position: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
decomposition: [2, 1]
rebalance: {imbalance: 1.2}
