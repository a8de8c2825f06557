# One grain on a straight path (prescribed_grains) presses into one fixed contact point
# (rigid_barrier, an OBJ mesh of a single vertex): the impulse on the point has a closed form.
run:
  name: single_contact
  duration: 0.01
grains:
  young_modulus: 1.0e9
  poisson_ratio: 0.3
  impact_speed: 1.0
  list:
    - {id: 42, radius: 0.2, position: [-0.2, 0, 0], velocity: [1.0, 0, 0]}
barrier:
  mesh: {type: obj, file: single_vertex.obj}
solvers:
  dem: {command: prescribed_grains}
  shell: {command: rigid_barrier}
