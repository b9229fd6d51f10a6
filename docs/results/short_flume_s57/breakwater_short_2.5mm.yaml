# Short-flume twin of the paper's breakwater case (session 48), for the error ladder's
# `breakwater_short` case (scripts/error_ladder.py): input/solitary.yaml's breakwater, gauges,
# closure and numerics, but the wave is Grimshaw's third-order solitary wave (H = 0.07 m,
# h = 0.14 m) put in at x = -1.2 m instead of the Goring paddle, in a 2.7 m flume (-1.9 to 0.8 m)
# run to 1.2 s: the transmitted crest passes E3 at about 1.1 s, before the end wall's reflection
# returns. K_T only (K_R's window, 0.6-1.6 s after the E1 crest, is beyond the record). A
# sixteenth of the full flume's particle-steps per level, so 1.25 mm (264,000 particles) takes
# about 1.5 h on 2 cores. The ladder scales spacing, dt, shifting.beta and collision.contact_time
# with L0 from this 5 mm base.
scene: short flume, Grimshaw start, breakwater
domain: {lo: [-1.95, -0.05], hi: [0.85, 0.6]}
# The lattice is perturbed by 0.02 L0 (session 49): on the exact lattice the 2.5 mm level failed at
# t = 0.73 s at the seaward toe. The water under the crest is squeezed into rows (0.57 x 1.6 L0 at
# the face), an exact lattice stays exactly in rows (the pairwise shift cancels), the arc method
# then calls interior particles surface (p = 0) and one is shot out (docs/stability.md).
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
