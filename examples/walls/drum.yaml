# A rotating drum (radius 25 mm, 12 mm deep, turning at 2 rad/s: Froude number 0.01, the rolling
# regime): its bed of 240 spheres settles, is carried up by friction with the drum and rolls down
# its free surface at the dynamic angle of repose (plot.py measures it from trajectory.csv).
name: drum
dimension: 3
time: {end: 3.0, step: 4.0e-6}
gravity: [0.0, -9.81, 0.0]
contact: {law: spring-dashpot, contact_time: 2.0e-4, restitution: 0.5, friction: 0.5, rolling_friction: 0.05}
walls:
  - name: drum
    cylinder: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.025, length: 0.012}
    rotation: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], rate: 2.0}
  - {name: back, disc: {center: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], radius: 0.025},
     rotation: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], rate: 2.0}}
  - {name: front, disc: {center: [0.0, 0.0, 0.012], normal: [0.0, 0.0, -1.0], radius: 0.025},
     rotation: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], rate: 2.0}}
generate:
  - lattice: {kind: cubic, spacing: 0.0031, counts: [10, 8, 3], origin: [-0.014, -0.016, 0.0029]}
    particle: {radius: 0.0015, mass: 3.5e-5}
    velocity: {uniform: [-0.01, 0.01], seed: 4}
output: {every: 0.02, formats: [csv, vtk]}
