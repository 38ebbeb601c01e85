dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.01], velocity: [0.0, -0.1]}
  - {radius: 0.001, mass: 1.0e-5, position: [0.01, 0.02], velocity: [0.0, 0.0]}
unknown_00: 0
unknown_01: 1
unknown_02: 2
unknown_03: 3
unknown_04: 4
unknown_05: 5
unknown_06: 6
unknown_07: 7
unknown_08: 8
unknown_09: 9
unknown_10: 10
unknown_11: 11
unknown_12: 12
unknown_13: 13
unknown_14: 14
unknown_15: 15
unknown_16: 16
unknown_17: 17
unknown_18: 18
unknown_19: 19
unknown_20: 20
unknown_21: 21
unknown_22: 22
unknown_23: 23
unknown_24: 24
unknown_25: 25
unknown_26: 26
unknown_27: 27
unknown_28: 28
unknown_29: 29
