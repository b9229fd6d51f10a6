# Dam break striking the far wall (issue 5, stability): Martin & Moyce's column (a = 2.25 in)
# at a/20 in a tank 0.32 m long; the surge reaches the right wall at t = 0.16 s and runs up it.
# Pressure probes on the wall (half a spacing in front of it) give the impact peak and its time.
scene: dam break, wall impact
domain: {lo: [-0.01, -0.01], hi: [0.33, 0.8]}   # the jet runs up the far wall to 0.4 m and more
particles: {spacing: 0.0028575}        # a / 20
fluid:
  - {lo: [0.0, 0.0], hi: [0.05715, 0.1143]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.32, 0.0], normal: [-1.0, 0.0]}
cpm: {max_speed: 5.0}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.5, courant: 0.25, dt_max: 2.0e-4, retries: 2}
parts:
  shifting: {beta: 0.02}
  collision: {distance: 0.6, restitution: 0.2}
  probes:
    interval: 0.0005
    points:
      - {name: W03, position: [0.3186, 0.003]}
      - {name: W10, position: [0.3186, 0.010]}
      - {name: W20, position: [0.3186, 0.020]}
      - {name: W40, position: [0.3186, 0.040]}
output: {log_interval: 0}
