# A poured 3-D heap: 1000 glass-like spheres (r = 1.0-1.2 mm) fall from a narrow funnel region
# onto a rough floor (its rolling resistance keeps grains where they land) and build a cone whose
# slope is held by friction and rolling resistance (15.6 degrees here; about 25 s on one core).
# examples/heap/repose.py measures the angle of repose from trajectory.csv and draws the heap.
name: heap
dimension: 3
time: {end: 1.6, step: 1.0e-5}
gravity: [0.0, 0.0, -9.81]
contact: {law: spring-dashpot, contact_time: 5.0e-4, restitution: 0.3, friction: 0.5, rolling_friction: 0.1}
interactions:
  - {between: [grain, floor], friction: 0.8, rolling_friction: 0.5}   # a rough base: grains stay where they land
materials:
  grain: {density: 2500.0}
domain: {lower: [-0.06, -0.06, -0.01], upper: [0.06, 0.06, 0.08]}
walls:
  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}
insert:
  - region: {lower: [-0.005, -0.005, 0.035], upper: [0.005, 0.005, 0.05]}
    particle: {material: grain, radius: {uniform: [0.0010, 0.0012]}}
    velocity: [0.0, 0.0, 0.0]
    rate: 1250.0
    count: 1000
    seed: 3
remove:
  - {point: [0.0, 0.0, -0.005], normal: [0.0, 0.0, 1.0]}
output: {directory: out/heap, every: 0.02, formats: [csv, vtk], checkpoint_every: 0.2}
