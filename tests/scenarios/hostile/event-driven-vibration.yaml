dimension: 2
integrator: event-driven
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.01], velocity: [0.0, -0.1]}
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.02], velocity: [0.0, 0.0]}
walls:
  - {point: [0.0, 0.0], normal: [0.0, 1.0], vibration: {amplitude: 1.0e-4, frequency: 50.0}}
