// Free surface: still water stays still with a hydrostatic pressure and conserves its mass to
// round-off; a dam break spreads, conserves mass, and its front is written out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

TEST(lbm_FreeSurface, StillWaterIsHydrostaticAndConservesMass) {
  const double g = 1e-4;
  const ModelSpec spec = lattice_spec(0.8, {0, 0, -g});
  const LatticeModel m = make_lattice_model(spec);
  State st(make_grid(6, 6, 12, false, false, false));
  fill_region(st, below_plane_region({0, 0, 7.3}, {0, 0, 1}));
  fill_reservoir(st, box_region({-1, -1, 7}, {7, 7, 8}), {0, 0, -1}, 0.4 * 36);  // 40 % top layer
  finalize_fluid(st, m, true);
  Solver s(st, spec);
  ASSERT_TRUE(s.features().free_surface);
  const double m0 = lattice_mass(s.state());
  s.advance(10000);
  const double m1 = lattice_mass(s.state());
  const Diagnostics d = s.diagnostics();
  std::printf("still water: relative mass change %.3e, max lattice speed %.3e\n",
              std::abs(m1 - m0) / m0, d.max_lattice_speed);
  // Mass tracking is exactly antisymmetric; only round-off of the collision may change it.
  EXPECT_LT(std::abs(m1 - m0) / m0, 1e-10);
  EXPECT_LT(d.max_lattice_speed, 1e-4);  // at rest: spurious currents only
  // Hydrostatic: c_s^2 d(rho)/dz = -rho g in the liquid below the surface (2 % tolerance:
  // rho varies by 0.2 % over the depth, so rho g is constant to that accuracy).
  const Grid& gr = s.state().grid;
  for (int z = 1; z < 5; ++z) {
    const double r0 = density(s.state(), gr.index(3, 3, z)),
                 r1 = density(s.state(), gr.index(3, 3, z + 1));
    EXPECT_NEAR(kCs2 * (r0 - r1), r0 * g, 0.02 * g) << "z " << z;
  }
  EXPECT_FALSE(s.check().has_value());
}

TEST(lbm_FreeSurface, DamBreakSpreadsAndConservesMass) {
  const double g = 1e-4;
  const int nx = 48, w = 12, h = 16;
  ModelSpec spec = lattice_spec(0.6, {0, 0, -g});
  spec.collision = Collision::kTrt;
  const LatticeModel m = make_lattice_model(spec);
  Solver s(dam_break_state(m, nx, 3, 24, w, h), spec);
  const double m0 = lattice_mass(s.state());
  std::FILE* out = std::fopen("lbm_dam_break_front.csv", "w");
  ASSERT_NE(out, nullptr);
  std::fprintf(out, "# dam break %dx%d column, g=%g (lattice); T = t sqrt(2g/w), Z = front/w\n", w,
               h, g);
  std::fprintf(out, "step,T,Z,relative_mass_change\n");
  double front_prev = w, front = w;
  const Grid& gr = s.state().grid;
  const int steps = 900;
  for (int t = 0; t <= steps; t += 50) {
    if (t > 0) s.advance(50);
    front = 0;
    for (int x = 0; x < nx; ++x) {
      const std::size_t i = gr.index(x, 1, 0);
      if (s.state().fill[i] > 0.5) front = x + s.state().fill[i];
    }
    const double rel = (lattice_mass(s.state()) - m0) / m0;
    std::fprintf(out, "%d,%.4f,%.4f,%.3e\n", t, t * std::sqrt(2 * g / w), front / w, rel);
    EXPECT_GE(front, front_prev - 1.0) << "front receded at step " << t;
    front_prev = std::max(front_prev, front);
    ASSERT_FALSE(s.check().has_value()) << s.check()->message;
  }
  std::fclose(out);
  const double m1 = lattice_mass(s.state());
  EXPECT_LT(std::abs(m1 - m0) / m0, 1e-10);
  // Ritter's inviscid shallow-water front 2 sqrt(g h) t bounds the viscous front from above;
  // the front must have moved a good part of that distance.
  const double ritter = 2.0 * std::sqrt(g * h) * steps;
  std::printf(
      "dam break: front advanced %.1f cells, Ritter bound %.1f, relative mass change %.2e\n",
      front - w, ritter, (m1 - m0) / m0);
  EXPECT_GT(front - w, 0.2 * ritter);
  EXPECT_LT(front - w, 1.05 * ritter);
}

// A dam break draining through an outflow layer: the free-surface mass bookkeeping plus the
// counted outflow stays equal to the initial mass.
TEST(lbm_FreeSurface, DamBreakThroughOutflowCountsTheMassThatLeaves) {
  const double g = 2e-4;
  ModelSpec spec = lattice_spec(0.6, {0, 0, -g});
  spec.collision = Collision::kTrt;
  const LatticeModel m = make_lattice_model(spec);
  State st(make_grid(28, 3, 14, false, true, false));
  mark_outflow(st, box_region({27, -1, -1}, {29, 4, 15}));
  fill_region(st, box_region({0, -1, 0}, {10, 4, 10}));
  finalize_fluid(st, m, true);
  Solver s(st, spec);
  const double m0 = lattice_mass(s.state());
  s.advance(1500);
  const double out = s.state().outflow_mass, m1 = lattice_mass(s.state());
  std::printf("outflow dam break: %.1f %% of the mass left, balance error %.2e\n", 100 * out / m0,
              (m1 + out - m0) / m0);
  EXPECT_GT(out, 0.01 * m0);  // measured 2 % after 1500 steps
  EXPECT_NEAR(m1 + out, m0, 1e-10 * m0);
  EXPECT_FALSE(s.check().has_value());
}

// Droplets left in the air by a breaking surface: one next to the pool gives its mass to the
// pool's surface (mass conserved to round-off), one far from everything is held at rest. Without
// this handling such a cell exchanges no mass, and gravity accelerates it by g every step (after
// 2000 steps it would move at 2000 g, and the lattice-speed check would stop the run).
TEST(lbm_FreeSurface, DropletsMergeIntoTheSurfaceOrStayAtRest) {
  const double g = 1e-4;
  const ModelSpec spec = lattice_spec(0.8, {0, 0, -g});
  const LatticeModel m = make_lattice_model(spec);
  State st(make_grid(16, 4, 20, false, true, false));
  fill_region(st, below_plane_region({0, 0, 4.0}, {0, 0, 1}));  // pool: cells z = 0..3
  // A droplet one layer above the pool's interface layer, and one high up, each one cell.
  fill_reservoir(st, box_region({4, 1, 5}, {5, 2, 6}), {0, 0, -1}, 0.3);
  fill_reservoir(st, box_region({10, 1, 16}, {11, 2, 17}), {0, 0, -1}, 0.4);
  finalize_fluid(st, m, true);
  const Grid& gr = st.grid;
  const std::size_t near = gr.index(4, 1, 5), far = gr.index(10, 1, 16);
  ASSERT_EQ(st.flag[near], Cell::kInterface);
  ASSERT_EQ(st.flag[far], Cell::kInterface);
  Solver s(st, spec);
  const double m0 = lattice_mass(s.state());
  s.advance(1);
  EXPECT_EQ(s.state().flag[near], Cell::kGas) << "the droplet next to the pool was not merged";
  s.advance(1999);
  ASSERT_EQ(s.state().flag[far], Cell::kInterface);
  const Vec3 u = velocity(s.state(), m, far);
  const double speed = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  // Held at rest after every step, it can only have gained one step of gravity.
  EXPECT_LT(speed, 2 * g);
  EXPECT_NEAR(s.state().mass[far], 0.4, 1e-12);
  EXPECT_LT(std::abs(lattice_mass(s.state()) - m0) / m0, 1e-12);
  EXPECT_FALSE(s.check().has_value());
}
