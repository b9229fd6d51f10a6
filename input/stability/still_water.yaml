# Still water for 20,000 steps (issue 5, stability): a lattice tank 0.8 m x 0.4 m at L0 = 0.02 m,
# fixed dt = 1e-3 s, 20 s (140 sqrt(h/g)). Kinetic energy must stay below 1e-6 rho g h^3 per unit
# width after the start-up, the volume drift below 0.5 %.
scene: still water, long run
domain: {lo: [-0.05, -0.05], hi: [0.85, 0.6]}
particles: {spacing: 0.02}
fluid:
  - {lo: [0.0, 0.0], hi: [0.8, 0.4]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.8, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 20.0, dt: 1.0e-3}
parts:
  hydrostatic_check: {depth: 0.4, settle_time: 1.0}
output: {log_interval: 0, diagnostics_interval: 100}
