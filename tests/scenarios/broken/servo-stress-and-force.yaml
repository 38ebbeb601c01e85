dimension: 3
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}
walls:
  - {name: w, point: [0, 0, 0], normal: [0, 0, 1], servo: {stress: 10.0, force: 1.0, area: 1.0, gain: 1.0e-3, max_speed: 0.1}}
materials:
  grain: {density: 1175.0}
particles:
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.05, 0.05, 0.05], velocity: [0.0, 0.0, -0.2]}
