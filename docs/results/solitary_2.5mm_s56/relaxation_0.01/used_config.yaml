# cpm: the configuration of this run, defaults filled in (input: solA.yaml)
scene: solitary wave, flat bed, Grimshaw initial condition
particles:
  spacing: 0.0025
  perturbation: 0
  seed: 1
  extra: []
physics:
  density: 1000
  gravity: [0, -9.81]
time:
  end: 0.95
  max_steps: -1
  retries: 0
  dt: 0.00025
cpm:
  influence_radius: 2.1
  skin: 0.3
  arc_radius: 1
  arc_min_gap: 0
  arc_wall_skin: 0.5
  surface_pnd_ratio: 0
  surface_max_gap: 90
  surface_neighbor_fraction: 0
  ppe_diagonal_shift: 0
  ppe_gather: false
  weight: quadratic
  max_condition: 10000000000
  source: mixed
  gamma: 0.05
  density_relaxation_time: 0.01
  density_measure: voronoi
  pnd_source_near_surface: true
  pnd_term: position
  clamp_negative_pressure: true
  enclosed_voids: surface
  surface_gradient: first
  wall_min_distance: 0.25
  max_speed: 0
  inject_nan_at_step: -1
parallel:
  repartition_imbalance: 1.25
domain:
  lo: [-0.05, -0.05]
  hi: [3.05, 0.3]
fluid:
  - lo: [0, 0]
    hi: [3, 0.1]
    initial:
      type: solitary
      height: 0.02
      crest_x: 1
walls:
  - name: bed
    point: [0, 0]
    normal: [0, 1]
    slip: free
  - name: left
    point: [0, 0]
    normal: [1, 0]
    slip: free
  - name: right
    point: [3, 0]
    normal: [-1, 0]
    slip: free
output:
  dir: sA
  log_interval: 0
  diagnostics_interval: 10
parts:
  shifting:
    beta: 0.02
    max_shift: 0.2
    correct_velocity: true
    min_speed: 0
    speed: global
    strain_length: 0
    surface_band: free
    surface: tangential
  gauges:
    still_water_level: 0.1
    interval: 0.0025
    top_band: 1.5
    min_neighbors: 5
    points:
      - name: G0
        x: 1
      - name: G25
        x: 1.25
      - name: G50
        x: 1.5
      - name: G75
        x: 1.75
      - name: G100
        x: 2
