# Dam break at a/20 with checkpoints and field output, for the restart and output tests.
scene: dam break (restart test)
domain: {lo: [-0.01, -0.01], hi: [0.33, 0.16]}
particles: {spacing: 0.0028575}
fluid:
  - {lo: [0.0, 0.0], hi: [0.05715, 0.1143]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.32, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.06, courant: 0.25, dt_max: 2.0e-4}
cpm: {max_speed: 5.0}
parts:
  viscosity: {nu: 1.0e-6}
  shifting: {beta: 0.02}
  surge_front: {column_width: 0.05715}
fields: {interval: 0.01}
checkpoint: {interval: 0.03, keep: 2}
output: {log_interval: 0, diagnostics_interval: 5}
