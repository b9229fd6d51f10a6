# Long-flume twin of the short flume (session 55): input/ladder/breakwater_short.yaml, the same
# breakwater, gauges, closure, numerics and Grimshaw start (H = 0.07 m, crest at x = -1.2 m), in a
# 4.2 m flume (-2.6 to 1.6 m) run to 2.2 s, so that the record holds E1's reflection window
# (0.6-1.6 s after the E1 crest at about 0.43 s) and the whole passage of the transmitted wave at
# E3 before anything returns from either end wall: K_T and K_R. The left wall is 1.4 m behind
# the crest, where the wave's eta is 1.6e-4 H. scripts/reference/openfoam_flume.py --flume long
# sets up the same case for OpenFOAM's interFoam (docs/validation.md, Wave flume, session 55).
# 5 mm: 23,500 particles, 2,200 steps.
scene: long flume, Grimshaw start, breakwater
domain: {lo: [-2.65, -0.05], hi: [1.65, 0.6]}
# The lattice is perturbed by 0.02 L0 (session 49): on the exact lattice the 2.5 mm level failed at
# t = 0.73 s at the seaward toe. The water under the crest is squeezed into rows (0.57 x 1.6 L0 at
# the face), an exact lattice stays exactly in rows (the pairwise shift cancels), the arc method
# then calls interior particles surface (p = 0) and one is shot out (docs/stability.md).
particles: {spacing: 0.005, perturbation: 0.02, seed: 1}
fluid:
  - {lo: [-2.6, 0.0], hi: [1.6, 0.14], initial: {type: solitary, height: 0.07, crest_x: -1.2}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [-2.6, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [1.6, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 2.2, dt: 0.001, retries: 2}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6, surface_neighbor_fraction: 0.5}
parts:
  structures:
    min_distance: 0.5
    blocks:
      - {name: breakwater, x: 0.0, width: 0.02, height: 0.10}
  viscosity: {nu: 1.0e-6, mixing_length: 0.015, kappa: 0.41, free_surface: mps, implicit: true, rate: vorticity}
  shifting: {beta: 0.01, surface_band: tangential, speed: local, strain_length: 0.07}
  collision: {distance: 0.6, restitution: 0.2, contact_time: 0.001}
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
