# A Lees-Edwards shear cell: 1000 frictional spheres at volume fraction 0.45 in a box periodic on
# every axis, sheared at 20/s in x along y without walls. energy.csv gives the stress (contact and
# kinetic parts); plot.py draws the velocity profile against the imposed one and the effective
# friction mu = -(sxy + kxy) / (syy + kyy) over time. Run: fracdem run examples/shear/cell.yaml -o out/shear
name: shear-cell
dimension: 3
time: {end: 0.5, step: 4.0e-6}
domain:
  lower: [0.0, 0.0, 0.0]
  upper: [0.021, 0.021, 0.021]
  periodic: [true, true, true]
  shear: {rate: 20.0, flow: x, gradient: y}
contact: {law: spring-dashpot, contact_time: 2.0e-4, restitution: 0.7, friction: 0.5}
generate:
  - lattice: {kind: cubic, spacing: 0.0021, counts: [10, 10, 10], origin: [0.00105, 0.00105, 0.00105]}
    particle: {radius: 0.001, mass: 1.047e-5}
    velocity: {uniform: [-0.05, 0.05], seed: 7}
output: {every: 0.005, formats: [csv, vtk]}
