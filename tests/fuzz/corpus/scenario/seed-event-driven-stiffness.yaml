dimension: 1
time: {end: 1.0, step: 0.01}
integrator: event-driven
contact: {law: spring-dashpot, stiffness: 1000.0, damping: 0.0}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.0], velocity: [1.0]}
