# A periodic granular gas, spring-dashpot, from a random packing (3-D, linked cells).
name: gas3d
dimension: 3
time: {end: 0.004, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.8}
neighbor: {method: linked-cells}
domain: {lower: [0.0, 0.0, 0.0], upper: [0.012, 0.012, 0.012], periodic: [true, true, true]}
generate:
  - random: {region: {lower: [0.0, 0.0, 0.0], upper: [0.012, 0.012, 0.012]}, count: 30, seed: 9}
    particle: {radius: {uniform: [0.0009, 0.0011]}, mass: 5.0e-6}
    velocity: {normal: 0.5, seed: 10}
output: {every: 2.0e-4, formats: [csv]}
