// Moving-wall bounce-back (Couette flow, exact for a linear profile) and the outflow boundary
// (mass leaving is counted: fluid mass + outflow = initial mass to round-off).
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

TEST(lbm_Boundaries, CouetteFlowUnderMovingLidIsLinear) {
  const int n = 12;
  const double lid = 0.02;
  const ModelSpec spec = lattice_spec(0.9);
  const LatticeModel m = make_lattice_model(spec);
  State st(make_grid(1, 1, n, true, true, false));
  mark_walls(st, box_region({-1, -1, n - 1.0}, {2, 2, n + 1.0}), {lid, 0, 0});
  fill_region(st, [](const Vec3&) { return true; });
  finalize_fluid(st, m, false);
  Solver s(st, spec);
  const double nu = 0.4 * kCs2;
  s.advance(int(10 * (n - 1) * (n - 1) / nu));
  double err = 0;
  for (int z = 0; z < n - 1; ++z) {
    const double exact = lid * (z + 0.5) / (n - 1.0);  // walls at z = 0 and z = n - 1 (faces)
    err = std::max(err, std::abs(velocity(s.state(), m, s.state().grid.index(0, 0, z)).x - exact));
  }
  // Bounce-back with the moving-wall term reproduces a linear profile exactly (to the residual
  // of the transient, ~1e-6 of the lid speed after 10 diffusion times).
  EXPECT_LT(err, 1e-6 * lid);
}

TEST(lbm_Boundaries, OutflowMassIsCountedExactly) {
  const ModelSpec spec = lattice_spec(0.7, {2e-5, 0, 0});
  const LatticeModel m = make_lattice_model(spec);
  State st(make_grid(20, 4, 6, false, true, false));
  mark_outflow(st, box_region({19, -1, -1}, {21, 5, 7}));
  fill_region(st, [](const Vec3&) { return true; });
  finalize_fluid(st, m, false);
  Solver s(st, spec);
  ASSERT_FALSE(s.features().free_surface);
  const double m0 = lattice_mass(s.state());
  s.advance(400);
  const double out = s.state().outflow_mass, m1 = lattice_mass(s.state());
  EXPECT_GT(out, 1e-3 * m0);
  EXPECT_NEAR(m1 + out, m0, 1e-12 * m0);
  EXPECT_FALSE(s.check().has_value());
  EXPECT_NEAR(s.diagnostics().outflow_mass, out, 1e-15);  // units 1: SI equals lattice
}
