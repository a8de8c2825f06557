# A scene with only grains: the orchestrator must launch the dem role alone.
run:
  name: grains_only
  duration: 0.01
grains: {}
solvers:
  dem:
    command: coupled_mass
    options: {mass: 1.0, position: 0.0, velocity: 1.0, dt: 1.0e-3}
