# Still water from a lattice randomly perturbed by 0.25 L0 (issue 5, stability; the suite also
# runs 0.2 and 0.3): 0.8 m x 0.4 m, L0 = 0.02 m, dt = 1e-3 s, 3 s. A disordered start brings pairs
# much closer than L0; the collision model at 0.8 L0 keeps them apart (docs/stability.md: at 0.6 L0
# the 0.3 L0 start ends with 5 J/m of kinetic energy, without it every start above 0.1 L0 blew up).
scene: still water, perturbed start
domain: {lo: [-0.05, -0.05], hi: [0.85, 0.6]}
particles: {spacing: 0.02, perturbation: 0.25, seed: 11}
fluid:
  - {lo: [0.0, 0.0], hi: [0.8, 0.4]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.8, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 3.0, dt: 1.0e-3}
parts:
  shifting: {beta: 0.02}
  collision: {distance: 0.8, restitution: 0.2}
  hydrostatic_check: {depth: 0.4, settle_time: 1.0}
output: {log_interval: 0, diagnostics_interval: 20}
