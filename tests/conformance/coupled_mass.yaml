# Conformance scene for coupled_mass in the dem role.
run: {duration: 1.0}
grains: {}
solvers:
  dem:
    command: coupled_mass
    options: {mass: 1.0, position: 0.0, velocity: 1.0, stiffness: 0.0, dt: 1.0e-3}
