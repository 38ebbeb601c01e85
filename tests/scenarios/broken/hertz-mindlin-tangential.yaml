dimension: 3
time: {end: 0.001, step: 1.0e-8}
contact: {law: hertz-mindlin, friction: 0.3, tangential_stiffness: 1.0e5}
materials:
  glass: {density: 2500.0, young: 6.3e10, poisson: 0.23, restitution: 0.9}
walls:
  - {name: floor, point: [0, 0, 0], normal: [0, 0, 1]}
particles:
  - {material: glass, radius: 0.001, position: [0.0, 0.0, 0.002], velocity: [0.0, 0.0, -1.0]}
