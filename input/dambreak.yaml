# Dam break (Martin & Moyce 1952, a = 2.25 in): a water column a wide and 2a high collapses
# in a tank 5.6 a long. The surge front is compared with the experiment.
scene: dam break
domain: {lo: [-0.01, -0.01], hi: [0.33, 0.16]}
particles: {spacing: 0.00142875}        # a / 40
fluid:
  - {lo: [0.0, 0.0], hi: [0.05715, 0.1143]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.32, 0.0], normal: [-1.0, 0.0]}
cpm: {max_speed: 5.0}     # stop (with a dump) if a particle exceeds 5 m/s: far above the surge speed
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.17, courant: 0.25, dt_max: 2.0e-4}
parts:
  shifting: {beta: 0.02}
  collision: {distance: 0.6, restitution: 0.2}   # without it a/80 blew up at T = 2.34 (near-bed clumps)
  surge_front: {column_width: 0.05715, reference: data/martin_moyce_1952_a225in.csv, T_max: 3.0}
output: {log_interval: 100}
