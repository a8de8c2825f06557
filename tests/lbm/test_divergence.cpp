// Divergence detection names the criterion, the cell and the step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;
using ::testing::HasSubstr;

TEST(lbm_Divergence, HealthyStateReportsNothing) {
  const ModelSpec spec = lattice_spec(0.8);
  Solver s(full_state(make_grid(6, 5, 4, true, true, true), make_lattice_model(spec)), spec);
  s.advance(3);
  EXPECT_FALSE(s.check().has_value());
}

TEST(lbm_Divergence, NanIsReportedWithCellAndStep) {
  const ModelSpec spec = lattice_spec(0.8);
  const LatticeModel m = make_lattice_model(spec);
  State st = full_state(make_grid(6, 5, 4, true, true, true), m);
  st.f[5 * st.grid.stride() + st.grid.index(2, 3, 1)] = std::numeric_limits<double>::quiet_NaN();
  st.step = 42;
  Solver s(st, spec);
  const auto d = s.check();
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->criterion, "NaN");
  EXPECT_THAT(d->message, HasSubstr("(2, 3, 1)"));
  EXPECT_THAT(d->message, HasSubstr("step 42"));
}

TEST(lbm_Divergence, SpeedAndNegativeDensityAndMassDrift) {
  const ModelSpec spec = lattice_spec(0.8);
  const LatticeModel m = make_lattice_model(spec);
  State st = full_state(make_grid(6, 5, 4, true, true, true), m);
  Solver base(st, spec);
  State fast = st;
  set_equilibrium(fast, fast.grid.index(1, 1, 1), 1.0, {0.5, 0, 0});
  base.restore(fast);
  auto d = base.check();
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->criterion, "lattice speed");
  EXPECT_THAT(d->message, HasSubstr("(1, 1, 1)"));

  State neg = st;
  set_equilibrium(neg, neg.grid.index(4, 0, 2), -0.1, {});
  base.restore(neg);
  d = base.check();
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->criterion, "negative density");

  State heavy = st;
  set_equilibrium(heavy, heavy.grid.index(0, 0, 0), 1.5, {});
  base.restore(heavy);
  d = base.check();
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->criterion, "mass drift");
}

// The per-window figures (with the mass upstream of x = 8) against a plain cell-by-cell sum over
// the state (lattice units, so the
// SI figures are the lattice ones), on a free-surface dam break with walls, 1 and 2 threads.
// inspect() sums plane by plane and then the planes: the grouping differs from one running sum,
// so the sums agree to rounding, ~1e-16 per added cell over ~2e4 cells: 1e-11 relative. The
// largest speed is the same maximum of the same kind of values: 1e-14. The counts are exact, and
// one and two threads give the same bits.
TEST(lbm_Divergence, InspectionFiguresEqualACellByCellSum) {
  const ModelSpec spec = lattice_spec(0.6, {1e-4, 0, -2e-4});
  const LatticeModel m = make_lattice_model(spec);
  State init = dam_break_state(m, 40, 16, 30, 14, 22);
  mark_walls(init, box_region({20, -1, -1}, {23, 6, 4}));
  ASSERT_GE(init.grid.cells(), kParallelMin);
  Solver s(init, spec);
  s.advance(40);
  const State& st = s.state();
  const Grid& g = st.grid;
  double mass = 0, p[3] = {0, 0, 0}, ke = 0, umax = 0, upstream = 0;
  std::int64_t liquid = 0, interface = 0;
  const int cut = 8;  // inside the column (14 cells wide at the start)
  for (std::size_t i = 0; i < g.cells(); ++i) {
    if (st.flag[i] != Cell::kLiquid && st.flag[i] != Cell::kInterface) continue;
    double f[kQ], rho, j[3];
    for (int q = 0; q < kQ; ++q) f[q] = st.f[q * g.stride() + i];
    moments(f, rho, j);
    double u[3], u2 = 0;
    for (int a = 0; a < 3; ++a) {
      u[a] = (j[a] - 0.5 * rho * m.g[a]) / rho;
      u2 += u[a] * u[a];
    }
    const double cm = st.flag[i] == Cell::kInterface ? st.mass[i] : rho;
    mass += cm;
    if (int(i % std::size_t(g.nx)) < cut) upstream += cm;
    for (int a = 0; a < 3; ++a) p[a] += cm * u[a];
    ke += 0.5 * cm * u2;
    umax = std::max(umax, std::sqrt(u2));
    (st.flag[i] == Cell::kLiquid ? liquid : interface) += 1;
  }
  ASSERT_GT(interface, 100);
  ASSERT_GT(umax, 1e-3);  // the column moves
  omp_set_num_threads(1);
  const Diagnostics one = s.inspect({}, cut).diagnostics;
  omp_set_num_threads(2);
  const Diagnostics d = s.inspect({}, cut).diagnostics;
  EXPECT_NEAR(d.fluid_mass, mass, 1e-11 * mass);
  ASSERT_GT(upstream, 0.2 * mass);  // the cut splits the fluid
  ASSERT_LT(upstream, 0.8 * mass);
  EXPECT_NEAR(d.mass_upstream, upstream, 1e-11 * mass);
  EXPECT_EQ(s.diagnostics().mass_upstream, 0.0);  // no cut
  const double pn = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  EXPECT_NEAR(d.momentum.x, p[0], 1e-11 * pn);
  EXPECT_NEAR(d.momentum.y, p[1], 1e-11 * pn);
  EXPECT_NEAR(d.momentum.z, p[2], 1e-11 * pn);
  EXPECT_NEAR(d.kinetic_energy, ke, 1e-11 * ke);
  EXPECT_NEAR(d.max_lattice_speed, umax, 1e-14 * umax);
  EXPECT_EQ(d.liquid_cells, liquid);
  EXPECT_EQ(d.interface_cells, interface);
  for (double v :
       {one.fluid_mass - d.fluid_mass, one.mass_upstream - d.mass_upstream,
        one.momentum.x - d.momentum.x, one.momentum.y - d.momentum.y, one.momentum.z - d.momentum.z,
        one.kinetic_energy - d.kinetic_energy, one.max_lattice_speed - d.max_lattice_speed})
    EXPECT_EQ(v, 0.0);
}

// The first diverged cell in cell order, whichever thread inspects its plane and in whichever
// layout the in-place solver left the distributions: NaNs in planes z = 10 and z = 2 (after a
// step in the cells their directions carry them to) are reported at the same cell by the two-array
// solver and by the in-place one half-way through its pair, on 1 and 2 threads.
TEST(lbm_Divergence, FirstDivergedCellInEitherLayoutAndAnyThreadCount) {
  const ModelSpec spec = lattice_spec(0.8);
  const LatticeModel m = make_lattice_model(spec);
  State st = full_state(make_grid(32, 32, 16, false, true, false), m);
  ASSERT_GE(st.grid.cells(), kParallelMin);
  // z = 10 lies in the second thread's half of the planes, z = 2 in the first's.
  st.f[3 * st.grid.stride() + st.grid.index(20, 9, 10)] = std::numeric_limits<double>::quiet_NaN();
  st.f[7 * st.grid.stride() + st.grid.index(5, 30, 2)] = std::numeric_limits<double>::quiet_NaN();
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    Solver a(st, spec), b(st, spec);
    b.allow_in_place(false);
    ASSERT_TRUE(a.in_place());
    a.advance(1);
    b.advance(1);
    const auto da = a.check(), db = b.check();
    ASSERT_TRUE(da.has_value());
    ASSERT_TRUE(db.has_value());
    EXPECT_EQ(da->criterion, "NaN");
    EXPECT_EQ(da->message, db->message);
    // After a step each NaN sits in the cell its direction carried it to (y periodic).
    EXPECT_EQ(da->x, 5 + kC[7][0]);
    EXPECT_EQ(da->y, (30 + kC[7][1] + 32) % 32);
    EXPECT_EQ(da->z, 2 + kC[7][2]);
  }
  omp_set_num_threads(2);
}
