dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0], upper: [0.05, 0.05]}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
insert:
  - region: {lower: [0.01, 0.03], upper: [0.04, 0.045]}
    particle: {radius: 0.001, mass: 1.0e-5}
    rate: 1000.0
    count: 5
    start: 0.5
