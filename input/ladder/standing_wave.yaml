# Standing wave in a closed tank (numerics reference, Section 9): L = 1 m, h = 0.48 m, mode 1,
# eta = a cos(k x) sin(w t) with k = pi / L, a = 0.015 m (k a = 0.047, linear);
# w^2 = g k tanh(k h): period T = 1.1887 s. Three periods. Gauge W at the left wall. The tank starts
# flat with the wave's velocity at its zero crossing (fluid[].initial, docs/input.md).
scene: standing wave
domain: {lo: [-0.05, -0.05], hi: [1.05, 0.7]}
particles: {spacing: 0.01}
fluid:
  - {lo: [0.0, 0.0], hi: [1.0, 0.48], initial: {type: standing_wave, amplitude: 0.015, wavelength: 2.0}}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [1.0, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 3.6, dt: 1.0e-3}
parts:
  shifting: {beta: 0.02}
  gauges:
    still_water_level: 0.48
    interval: 0.005
    points:
      - {name: W, x: 0.0}
      - {name: M, x: 0.5}
output: {log_interval: 500}
