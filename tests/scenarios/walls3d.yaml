# Walls of every kind and motion through the command line: spheres tumbling in a turning drum
# closed by two discs, a plate and a cone beside it, a servo lid descending (walls.csv, the walls'
# VTK surfaces read back, a resume through the servo's offset identical to the uninterrupted run).
name: walls3d
dimension: 3
time: {end: 0.03, step: 2.0e-6}
gravity: [0.0, -9.81, 0.0]
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.6, friction: 0.5}
walls:
  - name: drum
    cylinder: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.02, length: 0.02}
    rotation: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], rate: 20.0}
  - {name: back, disc: {center: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], radius: 0.02}}
  - {name: front, disc: {center: [0.0, 0.0, 0.02], normal: [0.0, 0.0, -1.0], radius: 0.02}}
  - {name: shelf, rectangle: {center: [0.0, 0.05, 0.01], normal: [0.0, 1.0, 0.0], u: [1.0, 0.0, 0.0], size: [0.03, 0.02]}}
  - {name: hopper, cone: {apex: [0.0, 0.06, 0.01], axis: [0.0, 1.0, 0.0], half_angle: 0.6, from: 0.005, to: 0.02}}
  - name: lid
    point: [0.0, 0.1, 0.0]
    normal: [0.0, -1.0, 0.0]
    servo: {force: 0.01, gain: 1.0, max_speed: 0.1}
generate:
  - lattice: {kind: cubic, spacing: 0.0034, counts: [5, 3, 4], origin: [-0.0068, -0.016, 0.0039]}
    particle: {radius: 0.0015, mass: 1.4e-5}
    velocity: {uniform: [-0.1, 0.1], seed: 3}
output: {every: 5.0e-3, formats: [csv, vtk], checkpoint_every: 0.01}
