# Flat-bed flume, no structure: the Goring paddle (h = 0.14 m, H = 0.07 m) at x = 0, gauges at
# 10 h, 20 h and 40 h from the paddle (slow test, label "slow").
scene: flat flume
domain: {lo: [-0.05, -0.05], hi: [7.55, 0.4]}
particles: {spacing: 0.005}
fluid:
  - {lo: [0.0, 0.0], hi: [7.5, 0.14]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: paddle, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [7.5, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 4.75, courant: 0.25, dt_max: 1.0e-3}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6}
parts:
  wavemaker: {wall: paddle, depth: 0.14, height: 0.07}
  viscosity: {nu: 1.0e-6, mixing_length: 0.015, kappa: 0.41, free_surface: mps, implicit: true, rate: vorticity}   # Prandtl's mixing length 0.015 m (the middle of 0.07-0.09 of the 0.14-0.21 m deep lee layer) of the vorticity (none in a wave that does not break), the wall law, backward Euler (docs/input.md, parts.viscosity; docs/validation.md, session 45)
  shifting: {beta: 0.01, surface_band: tangential, speed: local}   # beta / L0 = 2 per m; U = the particle's own speed (docs/input.md, parts.shifting; docs/validation.md, session 25)
  collision: {distance: 0.6, restitution: 0.2}
  gauges:
    still_water_level: 0.14
    interval: 0.0025
    points:
      - {name: G10h, x: 1.4}
      - {name: G20h, x: 2.8}
      - {name: G40h, x: 5.6}
output: {log_interval: 500}
