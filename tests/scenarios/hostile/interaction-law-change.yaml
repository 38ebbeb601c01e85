dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, stiffness: 4000.0, damping: 0.01}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.01], velocity: [0.0, -0.1]}
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.02], velocity: [0.0, 0.0]}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
interactions:
  - {between: [default, floor], law: walton-braun, stiffness: 4000.0, unloading_stiffness: 5000.0}
