# Ren, Luo & Lin (2019), Table 2, case 4: breakwater width a = 0.10 m, height b = 0.08 m, on the coarse twin of
# input/solitary.yaml (L0 = 0.005 m); run all six with scripts/breakwater_study.py.
# Coordinates as in the paper: x = 0 at the breakwater's seaward face, paddle home at x = -2.5 m,
# end wall at x = 4.0 m (flume length 6.5 m); y = 0 on the bed.
scene: Ren et al. 2019 Table 2 case 4 (a = 0.10 m, b = 0.08 m), coarse
domain: {lo: [-2.55, -0.05], hi: [4.05, 0.6]}   # room for the run-up on the end wall
particles: {spacing: 0.005, perturbation: 0.02, seed: 1}   # [L0] an exact lattice is squeezed into rows under the crest that the shift never breaks up (docs/stability.md; docs/validation.md, sessions 49-50)
fluid:
  - {lo: [-2.5, 0.0], hi: [4.0, 0.14]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: paddle, point: [-2.5, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [4.0, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 5.0, courant: 0.25, dt_max: 1.0e-3, retries: 2}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6, surface_neighbor_fraction: 0.5}   # the last: a particle inside a sheet of surface particles gets p = 0 (docs/input.md, cpm)
parts:
  wavemaker: {wall: paddle, depth: 0.14, height: 0.07, start_time: 0.0}
  structures:
    min_distance: 0.5   # [L0] push-back at the breakwater; walls use cpm.wall_min_distance 0.25 (docs/validation.md, session 20)
    blocks:
      - {name: breakwater, x: 0.0, width: 0.10, height: 0.08}
  viscosity: {nu: 1.0e-6, mixing_length: 0.015, kappa: 0.41, free_surface: mps, implicit: true, rate: vorticity}   # Prandtl's mixing length 0.015 m (the middle of 0.07-0.09 of the 0.14-0.21 m deep lee layer) of the vorticity (none in a wave that does not break), the wall law, backward Euler (docs/input.md, parts.viscosity; docs/validation.md, session 45)
  shifting: {beta: 0.01, surface_band: tangential, speed: local, strain_length: 0.07}   # beta / L0 = 2 per m; U = the particle's own speed, at least 0.07 m times its strain rate (0.07 m alone failed case 3 at the toe at 5 mm, not with cpm.surface_neighbor_fraction; docs/input.md, parts.shifting; docs/validation.md, sessions 25 and 28-30)
  collision: {distance: 0.6, restitution: 0.2, contact_time: 1.0e-3}   # [s] L0 / (5 m/s): the impulse per second does not grow as the step shrinks (docs/validation.md, session 24)
  gauges:
    still_water_level: 0.14
    interval: 0.005
    points:
      - {name: E1, x: -0.657}
      - {name: E2, x: 0.010}
      - {name: E3, x: 0.357}
    transmission: {incident: E1, transmitted: E3, reflection_window: [0.6, 1.6]}
output: {log_interval: 250, diagnostics_interval: 20}
