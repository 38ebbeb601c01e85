dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0], vibration: {amplitude: 1.0e300, frequency: 1.0e10}}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.01], velocity: [0.0, -0.1]}
