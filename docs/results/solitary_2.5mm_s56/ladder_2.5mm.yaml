# Solitary wave in a flat flume from Grimshaw's third-order solution (numerics reference,
# Section 7): h = 0.1 m, H = 0.02 m (H/h = 0.2), crest at x = 1.0 m at t = 0, travelling +x
# with c = 1.0827 m/s. Gauges at 2.5, 5, 7.5 and 10 h of travel; 0.95 s (10 h).
scene: solitary wave, flat bed, Grimshaw initial condition
domain: {lo: [-0.05, -0.05], hi: [3.05, 0.3]}
particles: {spacing: 0.0025}
fluid:
  - {lo: [0.0, 0.0], hi: [3.0, 0.1], initial: {type: solitary, height: 0.02, crest_x: 1.0}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [3.0, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.95, dt: 0.00025}
parts:
  shifting: {beta: 0.02}
  gauges:
    still_water_level: 0.1
    interval: 0.0025
    points:
      - {name: G0, x: 1.0}
      - {name: G25, x: 1.25}
      - {name: G50, x: 1.5}
      - {name: G75, x: 1.75}
      - {name: G100, x: 2.0}
output: {log_interval: 0}
