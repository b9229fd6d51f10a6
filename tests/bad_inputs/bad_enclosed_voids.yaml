# expect: key 'cpm.enclosed_voids': unknown value 'fill' (allowed: surface, report, interior)
scene: small tank
domain: {lo: [-0.05, -0.05], hi: [0.45, 0.4]}
particles: {spacing: 0.01}
fluid:
  - {lo: [0.0, 0.0], hi: [0.4, 0.2]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.01, dt: 0.001}
cpm: {enclosed_voids: fill}
