// A free grain driven by the returned hydrodynamic load, integrated here with explicit Euler
// (one coupling window per LBM step, as a DEM would): a grain pulled through still fluid is
// decelerated, and a settling grain reaches a steady terminal velocity.
// With the simplified IBM the fluid fills the grain, so the returned load is the dynamic part
// only: buoyancy -rho_f V g is added by the grain side (docs/lbm.md, section 6).
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

namespace {

struct FreeGrain {
  GrainState s;
  double mass;
};

// One window: set the grain, advance one step, integrate the grain with the load plus `extra`.
void couple(Solver& solver, FreeGrain& g, Vec3 extra) {
  solver.set_grains(std::span(&g.s, 1));
  solver.advance(1);
  const Vec3 f = solver.window_loads()[0].force;
  g.s.velocity.x += (f.x + extra.x) / g.mass;
  g.s.velocity.y += (f.y + extra.y) / g.mass;
  g.s.velocity.z += (f.z + extra.z) / g.mass;
  g.s.position.x += g.s.velocity.x;
  g.s.position.y += g.s.velocity.y;
  g.s.position.z += g.s.velocity.z;
}

}  // namespace

TEST(lbm_Settling, GrainPulledThroughStillFluidIsDecelerated) {
  const ModelSpec spec = lattice_spec(0.8);
  Solver solver(full_state(make_grid(24, 16, 16, true, true, true), make_lattice_model(spec)),
                spec);
  const double r = 3.0, vol = 4.0 / 3.0 * M_PI * r * r * r;
  FreeGrain g{{1, r, {8, 8, 8}, {0.02, 0, 0}, {}}, 3.0 * vol};
  std::vector<double> v;
  for (int k = 0; k < 150; ++k) {
    couple(solver, g, {});
    v.push_back(g.s.velocity.x);
  }
  // The interior fluid is brought to the grain velocity at once (an instant drop, with an
  // explicit-coupling wiggle), then the grain and the fluid it drags relax together.
  double early = 0, late = 0;
  for (int k = 0; k < 10; ++k) early += v[k] / 10;
  for (int k = 100; k < 150; ++k) late += v[k] / 50;
  EXPECT_LT(late, early);
  for (double vk : v) EXPECT_LT(vk, 0.02);
  EXPECT_LT(g.s.velocity.x, 0.5 * 0.02);
  EXPECT_GT(g.s.velocity.x, 0.0);
}

TEST(lbm_Settling, SettlingGrainReachesTerminalVelocity) {
  const int nx = 16, ny = 16, nz = 48;
  const double r = 3.0, vol = 4.0 / 3.0 * M_PI * r * r * r, rho_ratio = 3.0, g = 2e-5;
  const double weight = (rho_ratio - 1.0) * vol * g;  // submerged weight (buoyancy added here)
  // In a periodic box the fluid must carry the opposite force, or it accelerates for ever.
  ModelSpec spec = lattice_spec(0.8, {0, 0, weight / double(nx * ny * nz)});
  Solver solver(full_state(make_grid(nx, ny, nz, true, true, true), make_lattice_model(spec)),
                spec);
  FreeGrain grain{{1, r, {8, 8, 38}, {}, {}}, rho_ratio * vol};
  std::vector<double> vz;
  for (int k = 0; k < 1600; ++k) {
    couple(solver, grain, {0, 0, -weight});
    vz.push_back(grain.s.velocity.z);
  }
  auto mean = [&](int a, int b) {
    double m = 0;
    for (int k = a; k < b; ++k) m += vz[k] / (b - a);
    return m;
  };
  const double v1 = mean(400, 1000), v2 = mean(1000, 1600);
  double spread = 0;
  for (int k = 1000; k < 1600; ++k) spread = std::max(spread, std::abs(vz[k] - v2));
  const double nu = 0.3 * kCs2, stokes = 2.0 / 9.0 * (rho_ratio - 1.0) * g * r * r / nu;
  std::printf("settling: mean v [400,1000) %.4e, [1000,1600) %.4e, spread %.1f %%, Stokes %.4e\n",
              v1, v2, 100 * spread / std::abs(v2), -stokes);
  EXPECT_LT(v2, 0.0);
  // Steady: the window means agree to 3 %; the remaining wiggle (<= 8 %) comes from cells
  // entering and leaving the voxelized grain as it moves through the lattice.
  EXPECT_NEAR(v2, v1, 0.03 * std::abs(v2));
  EXPECT_LT(spread, 0.08 * std::abs(v2));
  // Periodic images (solid fraction 0.9 %) slow the grain to ~0.6 of Stokes (Hasimoto); the
  // voxelized IBM sphere's effective radius is uncertain by ~a cell: a broad band.
  EXPECT_GT(std::abs(v2), 0.3 * stokes);
  EXPECT_LT(std::abs(v2), 1.5 * stokes);
}
