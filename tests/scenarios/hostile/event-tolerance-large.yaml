dimension: 2
time: {end: 0.01, step: 1.0e-6}
event_tolerance: 0.0005
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.01], velocity: [0.0, -0.1]}
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.02], velocity: [0.0, 0.0]}
