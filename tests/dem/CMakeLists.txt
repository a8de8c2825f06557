# DEM physics tests. Unit: small, checkable by hand. Verification: analytic or published
# references, tolerances justified in the sources.
dfb_add_gtest(dem_unit_tests
  SOURCES test_params.cpp test_walls.cpp test_neighbor.cpp test_generate.cpp test_timestep.cpp
          test_pair_batch.cpp
  LIBS dfb_dem_physics LABELS unit TIMEOUT 120)
dfb_add_gtest(dem_verification_tests
  SOURCES test_hertz.cpp test_restitution.cpp test_oblique.cpp test_energy.cpp
          test_integrators.cpp test_nodes.cpp test_checkpoint.cpp test_threads.cpp
          test_collapse.cpp test_divergence.cpp test_reorder.cpp test_moving_walls.cpp
          test_wall_loads.cpp test_wall_flags.cpp test_node_reach.cpp test_stability.cpp test_dense_stability.cpp
  LIBS dfb_dem_physics dfb_dem_reach LABELS verification TIMEOUT 300)

# The shipped granular column collapse, run alone (dem_solver run, the gate a removable wall)
# and checked from its HDF5 outputs with h5py: at rest, runout within the experiments' band.
dfb_add_scene_check(dem_CollapseScene.RunoutWithinTheExperimentsBand SCRIPT check_collapse.py
                    PROGRAM dem_solver SCENE ${PROJECT_SOURCE_DIR}/scenes/granular_collapse.yaml
                    RUN_DIR collapse_run TIMEOUT 600)

# The shipped dry scene "grains against a rigid barrier", run alone, checked from its HDF5
# outputs: at rest, the walls' forces (per-wall series) carry the deposit's weight.
dfb_add_scene_check(dem_BarrierScene.WallsCarryTheDepositsWeight SCRIPT check_barrier.py
                    PROGRAM dem_solver SCENE ${PROJECT_SOURCE_DIR}/scenes/dry_barrier.yaml
                    RUN_DIR barrier_run TIMEOUT 600)

# Wall names name the per-wall series: a duplicate is refused, naming the key and the other wall.
add_test(NAME dem_WallNames.DuplicateNameIsRefused
         COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/dem_solver check
                 ${CMAKE_CURRENT_SOURCE_DIR}/duplicate_wall_names.yaml)
set_tests_properties(dem_WallNames.DuplicateNameIsRefused PROPERTIES LABELS unit TIMEOUT 60
                     PASS_REGULAR_EXPRESSION
                     "walls\\[1\\]\\.name: 'floor' is already the name of walls\\[0\\]")
