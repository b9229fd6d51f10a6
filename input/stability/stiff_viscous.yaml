# Stiff viscous dam break (issue 5, stability): the a/20 column with nu = 0.02 m^2/s, so the
# explicit viscous limit L0^2 / (4 nu) = 1.0e-4 s binds below dt_max = 2e-4 s and the Courant
# step. cpm must limit dt and say so, not blow up.
scene: viscous dam break
domain: {lo: [-0.01, -0.01], hi: [0.33, 0.3]}
particles: {spacing: 0.0028575}
fluid:
  - {lo: [0.0, 0.0], hi: [0.05715, 0.1143]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0], slip: no_slip}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0], slip: no_slip}
  - {name: right, point: [0.32, 0.0], normal: [-1.0, 0.0], slip: no_slip}
cpm: {max_speed: 5.0}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.3, courant: 0.25, dt_max: 2.0e-4}
parts:
  viscosity: {nu: 0.02}
  shifting: {beta: 0.02}
output: {log_interval: 0}
