# LBM physics tests: unit (small, by hand) and verification (analytic references).
dfb_add_gtest(lbm_unit_tests SOURCES test_units_model.cpp test_kernels_agree.cpp
              test_divergence.cpp test_restart.cpp test_mesh.cpp LIBS dfb_lbm_physics LABELS unit TIMEOUT 120)
dfb_add_gtest(lbm_verification_tests SOURCES test_poiseuille.cpp test_bingham.cpp
              test_taylor_green.cpp test_free_surface.cpp test_grains.cpp
              test_boundaries.cpp test_reference_scene.cpp
              test_settling.cpp
              LIBS dfb_lbm_physics LABELS verification TIMEOUT 300)
dfb_add_gtest(lbm_driver_tests SOURCES test_driver.cpp LIBS dfb_lbm_driver LABELS unit TIMEOUT 120)
