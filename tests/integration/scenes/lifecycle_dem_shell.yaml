# Base scene of the life-cycle tests: the two-mass pair, 200 windows; tests replace the
# placeholder option below with fault options, and may shorten the reply deadline.
run:
  name: lifecycle
  duration: 0.5
grains: {}
barrier: {}
solvers:
  timeout: 20
  dem:
    command: coupled_mass
    options: {mass: 1.0, position: 0.0, stiffness: 40.0, rest_length: 1.0, dt: 1.0e-4, fault: none}
  shell:
    command: coupled_mass
    options: {mass: 2.0, position: 1.2, velocity: 0.5, dt: 1.0e-4}
coupling:
  dem_steps_per_exchange: 25
