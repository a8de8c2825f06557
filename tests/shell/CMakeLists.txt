# Tests of the thin-shell physics library (unit + verification tiers).
dfb_add_gtest(test_shell_unit
  SOURCES test_basis.cpp test_element.cpp test_model.cpp test_mesh.cpp
  LIBS dfb_shell_physics
  LABELS unit
  TIMEOUT 120)
dfb_add_gtest(test_shell_verification
  SOURCES test_plates.cpp test_scordelis_lo.cpp test_dynamics.cpp test_nonlinear.cpp
          test_barrier.cpp
  LIBS dfb_shell_physics
  LABELS verification
  TIMEOUT 300)
