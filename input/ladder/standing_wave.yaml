# Standing wave in a closed tank (numerics reference, Section 9): L = 1 m, h = 0.48 m, mode 1,
# eta = a cos(k x) sin(w t) with k = pi / L, a = 0.015 m (k a = 0.047, linear);
# w^2 = g k tanh(k h): period T = 1.1887 s. Three periods. Gauge W at the left wall, M at the node;
# S00-S19 at the midpoints x = (i + 1/2) L/20, from which scripts/error_ladder.py projects the surface
# on cos(k x) (the mode-1 amplitude, free of the other modes and of the contact line at the walls).
# The tank starts flat with the wave's velocity at its zero crossing (fluid[].initial, docs/input.md).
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
      - {name: S00, x: 0.025}
      - {name: S01, x: 0.075}
      - {name: S02, x: 0.125}
      - {name: S03, x: 0.175}
      - {name: S04, x: 0.225}
      - {name: S05, x: 0.275}
      - {name: S06, x: 0.325}
      - {name: S07, x: 0.375}
      - {name: S08, x: 0.425}
      - {name: S09, x: 0.475}
      - {name: S10, x: 0.525}
      - {name: S11, x: 0.575}
      - {name: S12, x: 0.625}
      - {name: S13, x: 0.675}
      - {name: S14, x: 0.725}
      - {name: S15, x: 0.775}
      - {name: S16, x: 0.825}
      - {name: S17, x: 0.875}
      - {name: S18, x: 0.925}
      - {name: S19, x: 0.975}
output: {log_interval: 500}
