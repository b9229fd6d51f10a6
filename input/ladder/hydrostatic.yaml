# Still water in a tank 0.8 m x 0.4 m (numerics reference, Section 9). Interior pressure against
# rho g (y_top - y) (the top particle row, where p = 0 is imposed: exact to round-off on a
# lattice) and against rho g (h - y) (the still-water level: first order in L0, the half spacing
# between the top row and the surface it stands for), and the largest speed after 0.5 s.
scene: hydrostatic tank, lattice
domain: {lo: [-0.05, -0.05], hi: [0.85, 0.6]}
particles: {spacing: 0.02}
fluid:
  - {lo: [0.0, 0.0], hi: [0.8, 0.4]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.8, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 1.0, dt: 1.0e-3}
parts:
  hydrostatic_check: {depth: 0.4, settle_time: 0.5}
output: {log_interval: 0}
