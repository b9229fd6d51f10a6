# cpm: the configuration of this run, defaults filled in (input: /work/s50/c5p_s2.yaml)
scene: solitary wave over a submerged breakwater (coarse)
particles:
  spacing: 0.005
  perturbation: 0.02
  seed: 2
  extra: []
physics:
  density: 1000
  gravity: [0, -9.81]
time:
  end: 3.6
  max_steps: -1
  retries: 2
  courant: 0.25
  dt_max: 0.001
cpm:
  influence_radius: 2.1
  skin: 0.3
  arc_radius: 1
  arc_min_gap: 0
  arc_wall_skin: 0.5
  surface_pnd_ratio: 0
  surface_max_gap: 90
  surface_neighbor_fraction: 0.5
  ppe_diagonal_shift: 1e-06
  ppe_gather: false
  weight: quadratic
  max_condition: 10000000000
  source: mixed
  gamma: 0.05
  density_relaxation_time: 0.02
  density_measure: voronoi
  pnd_source_near_surface: true
  pnd_term: position
  clamp_negative_pressure: true
  enclosed_voids: surface
  surface_gradient: first
  wall_min_distance: 0.25
  max_speed: 5
  inject_nan_at_step: -1
parallel:
  repartition_imbalance: 1.25
domain:
  lo: [-2.55, -0.05]
  hi: [4.05, 0.6]
fluid:
  - lo: [-2.5, 0]
    hi: [4, 0.14]
walls:
  - name: bed
    point: [0, 0]
    normal: [0, 1]
    slip: free
  - name: paddle
    point: [-2.5, 0]
    normal: [1, 0]
    slip: free
  - name: end
    point: [4, 0]
    normal: [-1, 0]
    slip: free
output:
  dir: /work/s50/c5p_s2
  log_interval: 250
  diagnostics_interval: 20
parts:
  wavemaker:
    wall: paddle
    depth: 0.14
    height: 0.07
    start_time: 0
    profile: kdv
    force_interval: 0.002
  structures:
    min_distance: 0.5
    blocks:
      - name: breakwater
        x: 0
        width: 0.02
        height: 0.1
        base: 0
  viscosity:
    nu: 1e-06
    smagorinsky: 0
    mixing_length: 0.015
    kappa: 0.41
    free_surface: mps
    rate: vorticity
    implicit: true
    rtol: 1e-10
  shifting:
    beta: 0.01
    max_shift: 0.2
    correct_velocity: true
    min_speed: 0
    speed: local
    strain_length: 0.07
    surface_band: tangential
    surface: tangential
  collision:
    distance: 0.6
    restitution: 0.2
    contact_time: 0.001
  gauges:
    still_water_level: 0.14
    interval: 0.005
    top_band: 1.5
    min_neighbors: 5
    points:
      - name: E1
        x: -0.657
      - name: E2
        x: 0.01
      - name: E3
        x: 0.357
    transmission:
      incident: E1
      transmitted: E3
      reflection_window: [0.6, 1.6]
  sections:
    interval: 0.02
    lines:
      - name: V1
        x: 0.06
        y_min: 0.0025
        y_max: 0.22
        points: 45
      - name: V2
        x: 0.1
        y_min: 0.0025
        y_max: 0.22
        points: 45
      - name: V3
        x: 0.14
        y_min: 0.0025
        y_max: 0.22
        points: 45
  tracers:
    interval: 0.01
    points:
      - name: P1
        position: [-0.06, 0.05]
      - name: P2
        position: [-0.02, 0.05]
      - name: P3
        position: [-0.06, 0.006]
      - name: P4
        position: [-0.006, 0.006]
      - name: P5
        position: [0.03, 0.05]
      - name: P6
        position: [0.07, 0.05]
      - name: P7
        position: [0.026, 0.006]
      - name: P8
        position: [0.07, 0.006]
  snapshots:
    times: [2.26, 2.3, 2.34, 2.38, 2.42, 2.46, 2.5, 2.54, 2.58, 2.62, 2.66, 2.7, 2.74, 2.78]
    window_lo: [-0.4, -0.01]
    window_hi: [0.6, 0.4]
checkpoint:
  interval: 0.5
  keep: 2
  wall_limit: 0
  wall_margin: -1
