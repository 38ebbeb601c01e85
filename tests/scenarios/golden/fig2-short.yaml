# The paper's Fig. 2 stack through its first collisions (fractional, a = 0.1).
name: fig2-short
dimension: 1
time: {end: 0.15, step: 2.0e-6}
# (recorded at the history tolerance of its time, tighter than the default: pinned)
contact: {law: fractional, alpha: 0.1, contact_time: 1.0e-4, restitution: 0.9, history_tolerance: 1.0e-9}
walls:
  - {name: plate, point: [0.0], normal: [1.0]}
particles:
  - {radius: 0.0014, mass: 1.35e-5, position: [0.0304], velocity: [-0.21]}
  - {radius: 0.0014, mass: 1.35e-5, position: [0.0336], velocity: [-0.21]}
  - {radius: 0.0014, mass: 1.35e-5, position: [0.0368], velocity: [-0.21]}
  - {radius: 0.0014, mass: 1.35e-5, position: [0.0400], velocity: [-0.21]}
output: {every: 1.0e-3, formats: [csv]}
