dimension: 1
time: {end: 0.01, step: 1.0e-6}
contact: {law: fractional, alpha: 0.1, contact_time: 1.0e-4, restitution: 0.9, overlap: sideways}
walls:
  - {name: plate, point: [0.0], normal: [1.0]}
materials:
  grain: {density: 1175.0}
particles:
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.01], velocity: [-0.21]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.02], velocity: [-0.21]}
