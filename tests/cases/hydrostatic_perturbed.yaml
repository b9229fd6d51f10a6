# Hydrostatic tank from a lattice randomly perturbed by 0.02 L0, 1 s (case_hydrostatic; the
# unperturbed runs go to 2 s).
scene: hydrostatic tank
domain: {lo: [-0.05, -0.05], hi: [1.05, 0.8]}
particles: {spacing: 0.01, perturbation: 0.02, seed: 3}
fluid:
  - {lo: [0.0, 0.0], hi: [1.0, 0.5]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [1.0, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 1.0, dt: 0.001}
parts:
  hydrostatic_check: {depth: 0.5, settle_time: 0.5}
output: {log_interval: 500}
