# Conformance scene for prescribed_grains (dem role): two grains on straight paths.
run: {duration: 0.01}
grains:
  impact_speed: 1.0
  list:
    - {id: 1, radius: 0.2, position: [-0.2, 0, 0], velocity: [1.0, 0, 0]}
    - {id: 2, radius: 0.1, position: [-1.0, 0.5, 0], velocity: [2.0, 0, 0]}
solvers:
  dem: {command: prescribed_grains, options: {trajectory: ballistic}}
