dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: hertz, stiffness: 3.0e6, damping: 0.0, alpha: 0.3}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.01], velocity: [0.0, -0.1]}
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.02], velocity: [0.0, 0.0]}
