dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
materials:
  grain: {density: 1175.0}
particles:
  - {material: grain, radius: 1.0e-110, position: [0.0, 0.0], velocity: [1.0, 0.0]}
