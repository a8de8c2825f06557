# LBM physics tests: unit (small, by hand) and verification (analytic references).
dfb_add_gtest(lbm_unit_tests SOURCES test_units_model.cpp test_kernels_agree.cpp
              test_box_aa.cpp test_sweep_in_place.cpp test_divergence.cpp test_restart.cpp test_mesh.cpp test_grain_map.cpp LIBS dfb_lbm_physics LABELS unit TIMEOUT 120)
dfb_add_gtest(lbm_verification_tests SOURCES test_poiseuille.cpp test_bingham.cpp
              test_taylor_green.cpp test_free_surface.cpp test_grains.cpp
              test_boundaries.cpp test_reference_scene.cpp
              test_settling.cpp test_martin_moyce.cpp
              LIBS dfb_lbm_physics LABELS verification TIMEOUT 300)
# Drag on a fixed sphere at three resolutions: ~20 s of CPU in the release build, labelled
# heavy as well (instrumented builds run the coarsest sphere only). Registered by hand:
# gtest_discover_tests passes one label only.
add_executable(lbm_drag_tests test_drag.cpp)
target_link_libraries(lbm_drag_tests PRIVATE dfb_lbm_physics dfb_warnings GTest::gtest
                                             GTest::gtest_main)
foreach(t SanganiAcrivosSeriesMatchesZickHomsy FixedSphereMatchesSchillerNaumannUnderRefinement)
  add_test(NAME lbm_Drag.${t} COMMAND lbm_drag_tests --gtest_filter=lbm_Drag.${t})
  set_tests_properties(lbm_Drag.${t} PROPERTIES LABELS "verification;heavy" TIMEOUT 600)
endforeach()
dfb_add_gtest(lbm_driver_tests SOURCES test_driver.cpp LIBS dfb_lbm_driver LABELS unit TIMEOUT 120)
# The shipped dam break, run standalone and checked from its HDF5 outputs with h5py: mass,
# rest, and the deposit's slope against the yield stress (lubrication theory).
dfb_add_scene_check(lbm_DamBreakScene.DepositIsHeldByTheYieldStress SCRIPT check_dam_break.py
                    PROGRAM lbm_solver SCENE ${PROJECT_SOURCE_DIR}/scenes/dam_break.yaml
                    RUN_DIR dam_break_run)
# Plane Couette flow under a wall moving by the scene's walls[].velocity, through the
# standalone driver; the test and its scene share a name.
dfb_add_scene_check(lbm_CouetteScene.LinearProfileBetweenMovingAndFixedWalls
                    SCRIPT check_couette_scene.py PROGRAM lbm_solver
                    SCENE ${CMAKE_CURRENT_SOURCE_DIR}/couette_scene.yaml RUN_DIR couette_scene_run
                    TIMEOUT 120)
