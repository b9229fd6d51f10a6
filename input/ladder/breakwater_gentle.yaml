# A gentle solitary wave over a submerged block, for the error ladder's `breakwater_gentle` case
# and its observed-order ctest (case_order_breakwater; scripts/error_ladder.py). The paper's
# case (input/solitary.yaml) breaks on its block, and there K_T rises by 1.7-1.9 % per halving of
# L0 down to 2.5 mm in cpm and in OpenFOAM's interFoam alike (docs/validation.md, Wave flume,
# sessions 54-55): a flow not in its asymptotic range at any spacing a CI machine can afford.
# This case keeps what the breakwater case is made of - fixed particles with dp/dn from
# gravity, the gauges, K_T and K_R by the same code, the flume numerics of input/solitary.yaml
# (push-back distances, density relaxation, shifting, collisions, retries) - on a flow that
# does not break: Grimshaw's wave H/h = 0.2 (the solitary ladder's, h = 0.1 m) over a block half
# the depth high and as wide as the depth, laminar (nu = 1e-6 m^2/s, no closure). It starts at
# x = 1.0 m, E1 at 1.5 m sees it at 0.46 s and the block's reflection 0.7-1.6 s later, E3 at
# 2.6 m the transmitted crest at about 1.5 s, before the end wall's reflection comes back.
# The ladder scales spacing, dt, shifting.beta and collision.contact_time with L0 from this
# 5 mm base (Courant number c dt / L0 = 0.22 at every level). The lattice is exact: the breaking
# flume inputs are perturbed by 0.02 L0 against rows squeezed under a breaking crest (session 49),
# which this wave does not make, and a perturbation would add a seed's scatter to the order.
# Session 57 (the start's columns hold the wave's water): K_T 84.3 / 90.7 / 94.4 / 96.5 % and
# K_R 25.5 / 17.3 / 16.4 / 15.7 % at 20 / 10 / 5 / 2.5 mm: K_T at a steady order 0.88 / 0.84,
# K_R 3.2 then 0.31 (session 56, before the start was mended: K_T 78.7 / 93.0 / 95.7 / 97.4 %,
# K_R 20.9 / 16.1 / 15.7 / 15.0 %; docs/validation.md, Error against run time).
# Session 58: interFoam on this flume gives K_T 97.35 / 97.36 / 97.83 % and K_R 13.2 / 13.8 / 14.1 %
# at 10 / 5 / 2.5 mm (scripts/reference/openfoam_flume.py --flume gentle; docs/results/
# gentle_interfoam_s58). cpm's single runs scatter by 1-3 points at 5 mm (a lattice perturbed by
# 0.001 L0); `cpm.enclosed_voids: interior` (small holes inside the water solved as water, not
# held at p = 0) lifts the 5 mm mean of four seeds from 93.8 to 97.3 % (docs/validation.md).
scene: gentle solitary wave over a submerged block
domain: {lo: [-0.05, -0.05], hi: [3.55, 0.3]}
particles: {spacing: 0.005}
fluid:
  - {lo: [0.0, 0.0], hi: [3.5, 0.1], initial: {type: solitary, height: 0.02, crest_x: 1.0}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: end, point: [3.5, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 2.1, dt: 1.0e-3, retries: 2}
cpm: {max_speed: 5.0, wall_min_distance: 0.25, density_relaxation_time: 0.02, ppe_diagonal_shift: 1.0e-6, surface_neighbor_fraction: 0.5}
parts:
  structures:
    min_distance: 0.5
    blocks:
      - {name: block, x: 2.0, width: 0.1, height: 0.05}
  viscosity: {nu: 1.0e-6}
  shifting: {beta: 0.01, surface_band: tangential, speed: local, strain_length: 0.07}
  collision: {distance: 0.6, restitution: 0.2, contact_time: 0.001}
  gauges:
    still_water_level: 0.1
    interval: 0.0025
    points:
      - {name: E1, x: 1.5}
      - {name: E3, x: 2.6}
    transmission: {incident: E1, transmitted: E3, reflection_window: [0.7, 1.6]}
output: {log_interval: 500}
