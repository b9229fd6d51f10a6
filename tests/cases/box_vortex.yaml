# The slowest Stokes eigenmode of a closed 0.2 x 0.2 m box with free-slip walls (fluid[].initial:
# box_vortex): psi = (U / k) sin(k x) sin(k y), k = pi / 0.2 m, an exact Navier-Stokes solution
# whose kinetic energy decays as exp(-2 nu lambda t), lambda = 2 k^2. No free surface, no gravity;
# the pure-Neumann PPE is made solvable by the diagonal shift, and the pressure of the vortex is
# negative in its core, so it is not clamped. L0 = 5 mm (1,600 particles). case_implicit_viscosity
# runs it with the viscous term explicit and implicit (parts.viscosity.implicit).
scene: viscous box vortex
domain: {lo: [-0.02, -0.02], hi: [0.22, 0.22]}
particles: {spacing: 0.005}
fluid:
  - {lo: [0.0, 0.0], hi: [0.2, 0.2], initial: {type: box_vortex, speed: 0.05}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: lid, point: [0.0, 0.2], normal: [0.0, -1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.2, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, 0.0]}
cpm: {ppe_diagonal_shift: 1.0e-6, clamp_negative_pressure: false}
time: {end: 1.0, dt: 2.0e-3}
parts:
  viscosity: {nu: 1.0e-3}
  shifting: {beta: 0.02}
output: {log_interval: 0, diagnostics_interval: 10}
