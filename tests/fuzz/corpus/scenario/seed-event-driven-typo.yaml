dimension: 1
time: {end: 1.0, step: 0.01}
integrator: event_driven
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.0], velocity: [1.0]}
