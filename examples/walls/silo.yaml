# A flat-bottomed silo (radius 20 mm) with a round outlet in its floor (an annulus), closed by a
# shutter while 2900 spheres of 2 mm fall from random places and settle, then discharging:
# beverloo.py runs it for three outlet sizes (this file's is 10 mm) and compares the rates with
# Beverloo's correlation.
name: silo
dimension: 3
time: {end: 1.8, step: 1.0e-5}
gravity: [0.0, 0.0, -9.81]
contact: {law: spring-dashpot, contact_time: 5.0e-4, restitution: 0.5, friction: 0.3}
walls:
  - name: silo
    cylinder: {axis_point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.02, length: 0.1}
  - {name: floor, disc: {center: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], radius: 0.02, inner_radius: 0.005}}
  - name: shutter
    disc: {center: [0.0, 0.0, -0.0001], normal: [0.0, 0.0, 1.0], radius: 0.008}
    velocity: {times: [0.4, 0.41], values: [[0.0, 0.0, 0.0], [0.0, 0.0, -2.0]]}
generate:
  - file: silo_particles.csv
remove:
  - {point: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0]}
output: {every: 0.02, formats: [csv]}
