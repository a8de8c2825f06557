# A square steel plate (1 m, h = 10 mm) read from a Gmsh file, simply supported on its four
# edges (four plane selections), under its own weight, solved quasi-statically: the centre
# deflection is Kirchhoff's w = 0.00406 q a^4 / D with q = rho h g (Timoshenko & Woinowsky-
# Krieger), w = 0.17 mm = 0.017 h, so the answer is linear. shell_driver_test.cpp runs variants.
run:
  name: shell_driver_plate
  duration: 1.0
barrier:
  mesh: {type: gmsh, file: shell_driver_plate_8x8.msh}
  material: {young_modulus: 2.0e11, poisson_ratio: 0.3, thickness: 0.01, density: 7850}
  stiffened_height: 0
  integrator: static
  supports:
    - {type: pinned, select: plane, point: [0, 0, 0], normal: [1, 0, 0]}
    - {type: pinned, select: plane, point: [1, 0, 0], normal: [1, 0, 0]}
    - {type: pinned, select: plane, point: [0, 0, 0], normal: [0, 1, 0]}
    - {type: pinned, select: plane, point: [0, 1, 0], normal: [0, 1, 0]}
solvers:
  shell: {command: shell_solver}
