# Dam break at a large Courant number (issue 5, stability; the suite runs 0.25, 0.5 and 1.0):
# a/20, dt_max 2e-3 s so that the Courant condition sets the step; a failed step is retried
# with half the step (time.retries) and counted (dt_reductions).
scene: dam break, Courant study
domain: {lo: [-0.01, -0.01], hi: [0.33, 0.8]}   # the jet runs up the far wall to 0.4 m and more
particles: {spacing: 0.0028575}
fluid:
  - {lo: [0.0, 0.0], hi: [0.05715, 0.1143]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.32, 0.0], normal: [-1.0, 0.0]}
cpm: {max_speed: 5.0}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.4, courant: 1.0, dt_max: 2.0e-3, retries: 3}
parts:
  shifting: {beta: 0.02}
  collision: {distance: 0.6, restitution: 0.2}
output: {log_interval: 0}
