# Two masses joined by a spring, one in the dem role and one in the shell role, exchanging
# contact-node states and nodal loads through the orchestrator. Exact solution: the relative
# coordinate oscillates with omega = sqrt(k (1/m1 + 1/m2)); the centre of mass moves uniformly.
run:
  name: two_masses_dem_shell
  duration: 1.0
grains: {}
barrier: {}
solvers:
  dem:
    command: coupled_mass
    options: {mass: 1.0, position: 0.0, velocity: 0.0, stiffness: 40.0, rest_length: 1.0, dt: 1.0e-4}
  shell:
    command: coupled_mass
    options: {mass: 2.0, position: 1.2, velocity: 0.5, dt: 1.0e-4}
coupling:
  dem_steps_per_exchange: 20
