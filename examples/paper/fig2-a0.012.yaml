# The paper's Fig. 2 (docs/paper.md): four identical particles stacked above a bottom plate, all
# moving towards it at 0.21 m/s; gaps of 4e-4 m between neighbours, 0.029 m to the plate; no
# gravity; k and c from a contact time of 1e-4 s and a restitution of 0.9 (the paper's convention:
# K = c^a k^(1-a)). At low a the first particle meets the plate more than once; from a of about
# 0.4 up the particles cluster and stay on the plate. Here a = 0.012.
name: fig2-a0.012
dimension: 1
time: {end: 0.3, step: 2.0e-6}
integrator: verlet
contact:
  law: fractional
  alpha: 0.012
  contact_time: 1.0e-4
  restitution: 0.9
  history: fast
  overlap: vector   # the paper's eq. 5 (in 1-D the same as the normal form)
walls:
  - {name: plate, point: [0.0], normal: [1.0]}
materials:
  grain: {density: 1175.0}
particles:
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0304], velocity: [-0.21]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0336], velocity: [-0.21]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0368], velocity: [-0.21]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0400], velocity: [-0.21]}
output:
  directory: out/paper/fig2-a0.012
  every: 1.0e-4
  formats: [csv, vtk]
  checkpoint_every: 0.05
