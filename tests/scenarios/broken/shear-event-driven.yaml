dimension: 3
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
integrator: event-driven
domain: {lower: [0, 0, 0], upper: [0.02, 0.02, 0.02], periodic: [true, true, true], shear: {rate: 5.0, flow: x, gradient: y}}
particles:
  - {radius: 0.0014, mass: 1.35e-5, position: [0.01, 0.01, 0.01], velocity: [0.0, 0.0, 0.0]}
