# cpm: the configuration of this run, defaults filled in (input: breakwater_short.yaml)
scene: short flume, Grimshaw start, breakwater
particles:
  spacing: 0.005
  perturbation: 0.02
  seed: 1
  extra: []
physics:
  density: 1000
  gravity: [0, -9.81]
time:
  end: 1.2
  max_steps: -1
  retries: 2
  dt: 0.001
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
  lo: [-1.95, -0.05]
  hi: [0.85, 0.6]
fluid:
  - lo: [-1.9, 0]
    hi: [0.8, 0.14]
    initial:
      type: solitary
      height: 0.07
      crest_x: -1.2
walls:
  - name: bed
    point: [0, 0]
    normal: [0, 1]
    slip: free
  - name: left
    point: [-1.9, 0]
    normal: [1, 0]
    slip: free
  - name: end
    point: [0.8, 0]
    normal: [-1, 0]
    slip: free
output:
  dir: s5_seed1
  log_interval: 200
  diagnostics_interval: 20
parts:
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
    interval: 0.0025
    top_band: 1.5
    min_neighbors: 5
    points:
      - name: E1
        x: -0.657
      - name: E2
        x: 0.01
      - name: E3
        x: 0.357
      - name: E4
        x: 0.6
    transmission:
      incident: E1
      transmitted: E3
      reflection_window: [0.6, 1.6]
checkpoint:
  interval: 0.1
  keep: 2
  wall_limit: 0
  wall_margin: -1
