# Isolated splash particles (issue 5, stability): a tank of still water with six single
# particles in the air above it (no neighbour at all) and two pairs; they fall, hit the water
# and must neither blow up nor stop the run.
scene: splash droplets over still water
domain: {lo: [-0.05, -0.05], hi: [0.85, 0.8]}
particles:
  spacing: 0.02
  extra: [0.1, 0.6, 0.25, 0.55, 0.4, 0.7, 0.55, 0.5, 0.7, 0.65, 0.3, 0.45,
          0.6, 0.6, 0.615, 0.61, 0.2, 0.7, 0.21, 0.716]
fluid:
  - {lo: [0.0, 0.0], hi: [0.8, 0.4]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.8, 0.0], normal: [-1.0, 0.0]}
cpm: {max_speed: 10.0}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 1.0, courant: 0.25, dt_max: 1.0e-3}
parts:
  shifting: {beta: 0.02}
  collision: {distance: 0.6, restitution: 0.2}
output: {log_interval: 0}
