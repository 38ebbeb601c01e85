# The paper's Fig. 3 (docs/paper.md): four equal particles in a plane, no gravity; particle 1 (id 0)
# moves at [0, 0.6] m/s into three at rest, which it meets at different moments: first particle 2
# (obliquely, 0.8 mm off its line), then particle 2 carries the momentum on to 4 and 3. The paper
# takes its coefficients from its ref. [7] without listing them; these are its Fig. 2 set (r = 1.4 mm,
# m = 1.35e-5 kg, k and c for a contact time of 1e-4 s and a restitution of 0.9). Here a = 0.5.
name: fig3-a0.5
dimension: 2
time: {end: 0.06, step: 1.0e-6}
contact: {law: fractional, alpha: 0.5, contact_time: 1.0e-4, restitution: 0.9, history: fast, overlap: vector}
materials:
  grain: {density: 1175.0}
particles:
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0, 0.0], velocity: [0.0, 0.6]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0008, 0.0060], velocity: [0.0, 0.0]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [-0.0012, 0.0110], velocity: [0.0, 0.0]}
  - {material: grain, radius: 0.0014, mass: 1.35e-5, position: [0.0032, 0.0112], velocity: [0.0, 0.0]}
output: {directory: out/paper/fig3-a0.5, every: 1.0e-4, formats: [csv]}
