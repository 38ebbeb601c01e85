dimension: 1
time: {end: 1.0, step: 1.0e-5}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}
materials:
  grain: {density: 1000.0}
interactions:
  - just a name
  - {between: [grain, nowhere], restitution: 0.5}
particles:
  - {radius: 0.001, material: grain, position: [0.0], velocity: [1.0]}
