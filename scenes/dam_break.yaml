# Dam break of Bingham mud (the paper's rheology: yield stress 500 Pa, plastic viscosity
# 50 Pa s, density 1500 kg/m^3): a column 0.5 m wide and 0.5 m high collapses along a closed
# box 2 m long. Quasi two-dimensional: periodic across y. Fluid only, so it runs standalone:
#   build/release/bin/lbm_solver run scenes/dam_break.yaml --out runs/dam_break
# or through the orchestrator (which launches only lbm_solver). Fields (fill level, velocity,
# pressure, apparent viscosity) every 0.1 s in RUN_DIR/fields/fluid.xdmf; the front stops
# where the yield stress holds the mud (series lbm/max_speed falls to ~0).
run:
  name: dam_break
  duration: 1.0
  output_interval: 0.1
fluid:
  density: 1500
  lattice_spacing: 0.02
  max_speed: 4.0
  domain_min: [0, 0, 0]
  domain_max: [2.0, 0.04, 0.8]
  periodic_y: true
  rheology: {model: bingham, yield_stress: 500, plastic_viscosity: 50}
  regions:
    - {type: box, min: [0, 0, 0], max: [0.5, 0.04, 0.5]}
