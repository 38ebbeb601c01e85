# A conical hopper read from an STL file (make_hopper.py writes it, in mm): spheres poured into
# the bin above it flow out through its 12 mm outlet and leave the run below it.
name: hopper
dimension: 3
time: {end: 1.5, step: 4.0e-6}
gravity: [0.0, 0.0, -9.81]
contact: {law: spring-dashpot, contact_time: 2.0e-4, restitution: 0.5, friction: 0.4, rolling_friction: 0.05}
walls:
  - name: hopper
    mesh: {file: hopper.stl, scale: 0.001, crease_angle: 0.35}
insert:
  - region: {lower: [-0.02, -0.02, 0.06], upper: [0.02, 0.02, 0.095]}
    particle: {radius: 0.0015, mass: 3.5e-5}
    velocity: [0.0, 0.0, -0.5]
    rate: 4000.0
    count: 1500
remove:
  - {point: [0.0, 0.0, -0.02], normal: [0.0, 0.0, 1.0]}
output: {every: 0.01, formats: [csv, vtk]}
