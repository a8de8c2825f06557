# Grains only (dem_solver standalone, no barrier): the demo's 30 boulders slide down the 15
# degree half-pipe, hitting each other and the wall, so that contact springs are active at the
# checkpoints. standalone_restart_test.cpp runs it straight and killed + resumed.
run:
  name: standalone_grains
  duration: 0.2
  output_interval: 0.05
gravity:
  slope_deg: 15
grains:
  density: 3500
  young_modulus: 5.0e8
  restitution: 0.5
  friction_angle_deg: 30
  impact_speed: 6.0
  generate:
    count: 30
    radius_min: 0.1
    radius_max: 0.25
    region_min: [-1.8, -1.5, -3.4]
    region_max: [-0.3, 1.5, -1.8]
    velocity: [5.0, 0, 0]
walls:
  - {type: cylinder, point: [0, 0, 0], axis: [1, 0, 0], radius: 4.0, inside: true, cut: true, cut_normal: [0, 0, 1]}
