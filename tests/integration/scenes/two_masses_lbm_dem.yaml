# Two masses joined by a spring, one in the lbm role and one in the dem role, exchanging grain
# states and grain loads once per window (the LBM-DEM coupling path).
run:
  name: two_masses_lbm_dem
  duration: 1.0
fluid:
  lattice_spacing: 0.1
  domain_min: [0, 0, 0]   # not used by the coupled_mass substitute
  domain_max: [1, 1, 1]
grains: {}
solvers:
  lbm:
    command: coupled_mass
    options: {mass: 2.0, position: 1.2, velocity: 0.5, stiffness: 40.0, rest_length: 1.0, dt: 1.0e-3}
  dem:
    command: coupled_mass
    options: {mass: 1.0, position: 0.0, velocity: 0.0, dt: 1.0e-4}
coupling:
  schedule: sequential
  window_lbm_steps: 4
