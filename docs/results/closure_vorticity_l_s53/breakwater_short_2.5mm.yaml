# The 2.5 mm level of input/ladder/breakwater_short.yaml (spacing, dt, shifting.beta and
# collision.contact_time halved, as scripts/error_ladder.py scales them), with snapshots near the
# seaward toe: the base of the session-53 screens at 2.5 mm (docs/validation.md, session 53).
scene: short flume, Grimshaw start, breakwater
domain: {lo: [-1.95, -0.05], hi: [0.85, 0.6]}
particles: {spacing: 0.0025, perturbation: 0.02, seed: 1}
fluid:
  - {lo: [-1.9, 0.0], hi: [0.8, 0.14], initial: {type: solitary, height: 0.07, crest_x: -1.2}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [-1.9, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [0.8, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 1.2, dt: 0.0005, retries: 2}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6, surface_neighbor_fraction: 0.5}
parts:
  structures:
    min_distance: 0.5
    blocks:
      - {name: breakwater, x: 0.0, width: 0.02, height: 0.10}
  viscosity: {nu: 1.0e-6, mixing_length: 0.015, kappa: 0.41, free_surface: mps, implicit: true, rate: vorticity}
  shifting: {beta: 0.005, surface_band: tangential, speed: local, strain_length: 0.07}
  collision: {distance: 0.6, restitution: 0.2, contact_time: 0.0005}
  snapshots: {times: [0.6, 0.7285, 0.8], window_lo: [-0.06, -0.01], window_hi: [0.03, 0.05]}
  gauges:
    still_water_level: 0.14
    interval: 0.0025
    points:
      - {name: E1, x: -0.657}
      - {name: E2, x: 0.010}
      - {name: E3, x: 0.357}
      - {name: E4, x: 0.6}
    transmission: {incident: E1, transmitted: E3, reflection_window: [0.6, 1.6]}
checkpoint: {interval: 0.1, keep: 2}
output: {log_interval: 200, diagnostics_interval: 20}
