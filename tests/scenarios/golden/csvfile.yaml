# Particles from a CSV file; fractional law without tension on a vibrating plate, direct history.
name: csvfile
dimension: 2
time: {end: 0.01, step: 1.0e-6}
gravity: [0.0, -9.81]
contact: {law: fractional, alpha: 0.3, contact_time: 1.0e-4, restitution: 0.9, history: direct-l1, no_tension: true}
walls:
  - {name: plate, point: [0.0, 0.0], normal: [0.0, 1.0], vibration: {amplitude: 2.0e-4, frequency: 100.0}}
generate:
  - file: csvfile-particles.csv
output: {every: 5.0e-4, formats: [csv]}
