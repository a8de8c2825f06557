// The paper's reference scene at a coarse resolution, built through the SI API exactly as in
// docs/lbm.md section 11: Bingham (sigma_y = 500 Pa, mu_pl = 50 Pa s, rho = 1500 kg/m^3),
// 15 degree slope, half-pipe channel W = 8 m, a reservoir given by its volume.
#include <gtest/gtest.h>

#include <cmath>

#include "lbm_solver/physics/geometry.hpp"
#include "lbm_solver/physics/solver.hpp"

using namespace dfb::lbm;

TEST(lbm_ReferenceScene, CoarseHalfPipeBinghamReleaseRunsAndConservesMass) {
  const double dx = 0.25;
  TimeStepInputs ts;
  ts.dx = dx;
  ts.top_speed = 10.0;
  const TimeStepChoice c = choose_time_step(ts);
  EXPECT_EQ(c.limit, "lattice Mach");
  ModelSpec spec;
  spec.units = Units(dx, c.dt, 1500.0);
  spec.fluid = {RheologyKind::kBingham, 50.0, 500.0};
  spec.collision = Collision::kTrt;
  const double a = 15.0 * M_PI / 180.0;
  spec.gravity = {9.81 * std::sin(a), 0, -9.81 * std::cos(a)};
  Grid grid;
  grid.nx = 48;
  grid.ny = 36;
  grid.nz = 24;
  grid.dx = dx;
  grid.origin = {0, -4.5, 0};
  State st(grid);
  mark_half_pipe(st, 0.0, 4.5, 4.0);
  const double placed = fill_reservoir(st, box_region({0, -5, 0}, {4, 5, 6}), spec.gravity, 40.0);
  EXPECT_NEAR(placed, 40.0, 1e-9);
  const LatticeModel m = make_lattice_model(spec);
  EXPECT_NEAR(m.tau0, 0.5 + 3.0 * (50.0 / 1500.0) * c.dt / (dx * dx), 1e-12);
  finalize_fluid(st, m, true);
  Solver solver(std::move(st), spec);
  // 40 m^3 at 1500 kg/m^3; the hydrostatic density adds ~1e-7 relative.
  const double m0 = solver.diagnostics().fluid_mass;
  EXPECT_NEAR(m0, 1500.0 * 40.0, 1e-6 * 1500.0 * 40.0);
  const GrainState grain{1, 0.2, {2.0, 0.0, 1.0}, {0.5, 0, 0}, {}};
  for (int w = 0; w < 4; ++w) {
    solver.set_grains(std::span(&grain, 1));
    solver.advance(5);
    const auto d = solver.check();
    ASSERT_FALSE(d.has_value()) << d->message;
  }
  const Diagnostics d = solver.diagnostics();
  EXPECT_NEAR(d.fluid_mass, m0, 1e-12 * m0);
  EXPECT_GT(d.momentum.x, 0.0);  // the released mass moves down the slope (+x)
}
