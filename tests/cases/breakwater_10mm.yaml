# The breakwater case of input/solitary_coarse.yaml at L0 = 0.01 m, to t = 3.2 s (past the
# reflected crest at E1), gauges only, with the mixing-length closure: case_rank_independence runs
# it at 1 and 2 ranks.
scene: solitary wave over a submerged breakwater (10 mm, gauges only)
domain: {lo: [-2.55, -0.05], hi: [4.05, 0.6]}
particles: {spacing: 0.01}
fluid:
  - {lo: [-2.5, 0.0], hi: [4.0, 0.14]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: paddle, point: [-2.5, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [4.0, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 3.2, courant: 0.25, dt_max: 1.0e-3}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6}
parts:
  wavemaker: {wall: paddle, depth: 0.14, height: 0.07, start_time: 0.0}
  structures:
    min_distance: 0.5   # [L0] push-back at the breakwater; walls use cpm.wall_min_distance 0.25 (docs/validation.md, session 20)
    blocks:
      - {name: breakwater, x: 0.0, width: 0.02, height: 0.10}
  viscosity: {nu: 1.0e-6, mixing_length: 0.004}
  shifting: {beta: 0.02}
  collision: {distance: 0.6, restitution: 0.2}
  gauges:
    still_water_level: 0.14
    interval: 0.005
    points:
      - {name: E1, x: -0.657}
      - {name: E2, x: 0.010}
      - {name: E3, x: 0.357}
    transmission: {incident: E1, transmitted: E3, reflection_window: [0.6, 1.6]}
output: {log_interval: 500, diagnostics_interval: 20}
