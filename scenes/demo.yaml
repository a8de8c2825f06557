# Default demo: 30 boulders (radius 0.1-0.25 m, as in the paper) slide down the 15 degree
# half-pipe channel (W = 8 m) into the paper's reference barrier, a half disc spanning the
# channel, and the force history on the barrier is recorded.
#
# The grains are the real DEM (dem_solver). The barrier is, until shell_solver lands (issue #6),
# the rigid_barrier substitute: its contact points (the net's nodes, 0.3 m apart) stay fixed and
# report the loads they receive. There is no fluid yet (lbm_solver, issue #4): a dry run.
run:
  name: demo
  duration: 0.3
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
barrier:
  mesh: {type: half_disc, center: [0, 0, 0], radius: 4.0, spacing: 0.3}
solvers:
  shell:
    command: rigid_barrier
coupling:
  dem_steps_per_exchange: 20
