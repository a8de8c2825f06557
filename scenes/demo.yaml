# Default demo: boulders strike the paper's reference barrier, a half disc of 4 m radius
# spanning the 8 m channel, on the 15 degree slope.
#
# Until the DEM and shell solvers land (issues #5, #6), both roles are played by substitutes:
# prescribed_grains moves the boulders on straight paths whatever acts on them, and
# rigid_barrier holds the net's contact points fixed and reports the loads they receive. The
# run therefore shows the co-simulation machinery (two processes in lockstep, DEM/shell
# exchanges, force history on the barrier), not a physical prediction.
run:
  name: demo
  duration: 0.06
gravity:
  slope_deg: 15
grains:
  density: 3500
  young_modulus: 1.0e9
  poisson_ratio: 0.3
  impact_speed: 2.0
  list:
    - {id: 1, radius: 0.25, position: [-0.26, 0.0, -3.0], velocity: [2.0, 0, 0]}
    - {id: 2, radius: 0.20, position: [-0.24, 0.9, -2.5], velocity: [2.0, 0, 0]}
    - {id: 3, radius: 0.22, position: [-0.30, -1.1, -2.8], velocity: [2.0, 0, 0]}
    - {id: 4, radius: 0.25, position: [-0.35, 1.8, -1.9], velocity: [2.0, 0, 0]}
    - {id: 5, radius: 0.18, position: [-0.28, -2.0, -1.6], velocity: [2.0, 0, 0]}
barrier:
  mesh: {type: half_disc, center: [0, 0, 0], radius: 4.0, spacing: 0.3}
solvers:
  dem:
    command: prescribed_grains
    options: {trajectory: linear}
  shell:
    command: rigid_barrier
coupling:
  dem_steps_per_exchange: 10
