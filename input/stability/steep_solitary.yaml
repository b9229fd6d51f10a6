# Steep solitary wave (H/h = 0.6; the suite also runs 0.7) over the base-case breakwater, a
# shortened flume (end wall 1.5 m behind the breakwater) at L0 = 0.01 m (issue 5, stability):
# the wave breaks over and behind the breakwater and splashes. The suite runs H/h = 0.7 at
# L0 = 0.005 m with parts.viscosity.mixing_length 0.004 m (docs/stability.md).
scene: steep solitary wave over a submerged breakwater
domain: {lo: [-2.55, -0.05], hi: [1.55, 0.6]}
particles: {spacing: 0.01}
fluid:
  - {lo: [-2.5, 0.0], hi: [1.5, 0.14]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: paddle, point: [-2.5, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [1.5, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 3.0, courant: 0.25, dt_max: 1.0e-3, retries: 2}
cpm: {max_speed: 6.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6}
parts:
  wavemaker: {wall: paddle, depth: 0.14, height: 0.084, start_time: 0.0}
  structures:
    min_distance: 0.5   # [L0] push-back at the breakwater; walls use cpm.wall_min_distance 0.25 (docs/validation.md, session 20)
    blocks:
      - {name: breakwater, x: 0.0, width: 0.02, height: 0.10}
  shifting: {beta: 0.02}
  collision: {distance: 0.6, restitution: 0.2}
  gauges:
    still_water_level: 0.14
    interval: 0.005
    points:
      - {name: E1, x: -0.657}
      - {name: E3, x: 0.357}
output: {log_interval: 0}
