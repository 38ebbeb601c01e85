dimension: 3
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}
walls:
  - {name: w, rectangle: {center: [0, 0, 0], normal: [0, 0, 1], u: [1, 0, 0], size: [1, 1]}, disc: {center: [0, 0, 0], normal: [0, 0, 1], radius: 1.0}}
materials:
  grain: {density: 1175.0}
particles:
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.05, 0.05, 0.05], velocity: [0.0, 0.0, -0.2]}
