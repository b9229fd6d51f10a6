# A solitary wave of H/h = 0.5 (Grimshaw's third-order solution, h = 0.14 m, H = 0.07 m) started
# at 5 h from the left wall of a flat flume at L0 = 10 mm, gauges at 10 h and 25 h: the crest
# must hold over 15 h of travel (test case_solitary_travel; the solver's own crest loss, without
# the wavemaker's reshaping), with parts.shifting.surface_band: tangential; with `free` (the
# default) it lost 5.4 % here.
scene: flat flume, Grimshaw start
domain: {lo: [-0.05, -0.05], hi: [4.25, 0.4]}
particles: {spacing: 0.01}
fluid:
  - {lo: [0.0, 0.0], hi: [4.2, 0.14], initial: {type: solitary, height: 0.07, crest_x: 0.7}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [4.2, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 2.2, courant: 0.25, dt_max: 1.0e-3}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6}
parts:
  viscosity: {nu: 1.0e-6}
  shifting: {beta: 0.02, surface_band: tangential}
  collision: {distance: 0.6, restitution: 0.2}
  gauges:
    still_water_level: 0.14
    interval: 0.0025
    points:
      - {name: G10h, x: 1.4}
      - {name: G25h, x: 3.5}
output: {log_interval: 500}
