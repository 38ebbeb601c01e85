# Spheres poured into a channel (periodic in y) with a floor and a back wall; thrown forward, they
# slide along the floor, collide, and leave through the remove plane at x = 12 mm: pouring and
# draining at once, 150 particles in all, some in the channel at any moment.
name: pour
dimension: 3
time: {end: 0.03, step: 2.0e-6}
gravity: [0.0, 0.0, -9.81]
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0, 0.0], upper: [0.02, 0.008, 0.02], periodic: [false, true, false]}
walls:
  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}
  - {name: back, point: [0.0, 0.0, 0.0], normal: [1.0, 0.0, 0.0]}
materials: {grain: {density: 2500.0}}
particles:
  - {material: grain, radius: 0.0008, position: [0.004, 0.004, 0.0008], velocity: [0.0, 0.0, 0.0]}
insert:
  - region: {lower: [0.0, 0.0, 0.002], upper: [0.006, 0.008, 0.008]}
    particle: {material: grain, radius: {uniform: [0.0006, 0.0008]}}
    velocity: [0.4, 0.0, -0.2]
    rate: 10000.0
    count: 150
    seed: 3
remove:
  - {point: [0.012, 0.0, 0.0], normal: [-1.0, 0.0, 0.0]}
neighbor: {sort_every: 200}
output: {every: 0.001, formats: [csv, vtk], checkpoint_every: 0.01}
