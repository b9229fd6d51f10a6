# Solitary wave in a flat flume from Grimshaw's third-order solution (numerics reference,
# Section 7): h = 0.1 m, H = 0.02 m (H/h = 0.2), crest at x = 1.0 m at t = 0, travelling +x
# with c = 1.0839 m/s. Gauges at 2.5, 5, 7.5 and 10 h of travel; 0.95 s (10 h).
# The flume inputs' shifting (beta / L0 = 2 per metre, scaled with L0 by the ladder; the band
# under the surface shifted along it only; each particle at its own speed) and a density
# relaxation time (the term's rate in physical time, the same at every level) since session 57;
# before, beta 0.02 at every level with the default band and speed, and `gamma` per step:
# crest errors 2.3 / 1.8 / 1.4 / 1.6 % at 20 / 10 / 5 / 2.5 mm, now 2.1 / 1.3 / 0.77 / 0.49 %
# (docs/validation.md, Error against run time).
scene: solitary wave, flat bed, Grimshaw initial condition
domain: {lo: [-0.05, -0.05], hi: [3.05, 0.3]}
particles: {spacing: 0.005}
fluid:
  - {lo: [0.0, 0.0], hi: [3.0, 0.1], initial: {type: solitary, height: 0.02, crest_x: 1.0}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [3.0, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.95, dt: 5.0e-4}
cpm: {density_relaxation_time: 0.01}
parts:
  shifting: {beta: 0.01, surface_band: tangential, speed: local}
  gauges:
    still_water_level: 0.1
    interval: 0.0025
    points:
      - {name: G0, x: 1.0}
      - {name: G25, x: 1.25}
      - {name: G50, x: 1.5}
      - {name: G75, x: 1.75}
      - {name: G100, x: 2.0}
output: {log_interval: 500}
