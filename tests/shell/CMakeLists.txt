# Tests of the thin-shell physics library (unit + verification tiers).
dfb_add_gtest(test_shell_unit
  SOURCES test_basis.cpp test_element.cpp test_model.cpp test_mesh.cpp
  LIBS dfb_shell_physics
  LABELS unit
  TIMEOUT 120)
