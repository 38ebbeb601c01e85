dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0], upper: [0.05, 0.05]}
insert:
  - region: {lower: [0.01, 0.03], upper: [0.04, 0.045]}
    particle: {radius: 0.001}
    rate: 1000.0
    count: 5
