dimension: 3
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}
walls:
  - {name: w, mesh: {file: mesh-open.stl, scale: 0.1, closed: true}}
particles:
  - {radius: 0.0014, mass: 1.35e-5, position: [0.05, 0.05, 0.05], velocity: [0.0, 0.0, -0.2]}
