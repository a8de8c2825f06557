// Body-force-driven Poiseuille flow between two plates (the closed z faces, half-way
// bounce-back). Analytic: u(z) = g/(2 nu) z (H - z), wall at the cell faces.
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

namespace {

// Relative L2 error of the steady profile on a 1 x 1 x n channel.
double poiseuille_error(int n, double tau, Collision c) {
  const double nu = (tau - 0.5) * kCs2;
  const double g = 8.0 * nu * 0.01 / (double(n) * n);  // u_max = 0.01
  ModelSpec spec = lattice_spec(tau, {g, 0, 0});
  spec.collision = c;
  Solver s(full_state(make_grid(1, 1, n, true, true, false), make_lattice_model(spec)), spec);
  s.advance(int(8.0 * n * n / nu));  // ~8 diffusion times: transient below 1e-10
  double e2 = 0, a2 = 0;
  for (int z = 0; z < n; ++z) {
    const double zz = z + 0.5;
    const double exact = g / (2 * nu) * zz * (n - zz);
    const double u = velocity(s.state(), s.model(), s.state().grid.index(0, 0, z)).x;
    e2 += (u - exact) * (u - exact);
    a2 += exact * exact;
  }
  return std::sqrt(e2 / a2);
}

}  // namespace

// BGK with half-way bounce-back is second order in dx at fixed tau: the error ratio between
// successive halvings must be close to 4 (order > 1.8 allows for the residual transient).
TEST(lbm_Poiseuille, BgkConvergesSecondOrderInDx) {
  const double e8 = poiseuille_error(8, 0.8, Collision::kBgk);
  const double e16 = poiseuille_error(16, 0.8, Collision::kBgk);
  const double e32 = poiseuille_error(32, 0.8, Collision::kBgk);
  const double p1 = std::log2(e8 / e16), p2 = std::log2(e16 / e32);
  std::printf("Poiseuille BGK tau=0.8: L2 errors %.3e %.3e %.3e, orders %.2f %.2f\n", e8, e16, e32,
              p1, p2);
  EXPECT_GT(p1, 1.8);
  EXPECT_GT(p2, 1.8);
  EXPECT_LT(e32, 2e-3);
}

// TRT with Lambda = 3/16 puts the bounce-back wall exactly half-way: the parabola is exact
// even on 8 cells (limited only by the steady-state residual).
TEST(lbm_Poiseuille, TrtMagicParameterIsExact) {
  EXPECT_LT(poiseuille_error(8, 0.8, Collision::kTrt), 1e-8);
  EXPECT_LT(poiseuille_error(8, 1.5, Collision::kTrt), 1e-8);
}

namespace {

// Relative error of the flux through a voxelized pipe of radius r (cells) against
// Hagen-Poiseuille Q = pi g r_e^4 / (8 nu), r_e the radius of equal area.
double pipe_flux_error(int r) {
  const int d = 2 * r + 2;
  const double tau = 1.1, nu = (tau - 0.5) * kCs2, g = 4.0 * nu * 0.01 / (r * r);  // u_max 0.01
  ModelSpec spec = lattice_spec(tau, {g, 0, 0});
  spec.collision = Collision::kTrt;
  const LatticeModel m = make_lattice_model(spec);
  State st(make_grid(1, d, d, true, false, false));
  mark_walls(st, subtract_region([](const Vec3&) { return true; },
                                 cylinder_region({0, d / 2.0, d / 2.0}, {1, 0, 0}, r)));
  fill_region(st, [](const Vec3&) { return true; });
  finalize_fluid(st, m, false);
  Solver s(st, spec);
  s.advance(int(5.0 * r * r / nu));
  double flux = 0, area = 0;
  for (std::size_t i = 0; i < s.state().grid.cells(); ++i) {
    if (s.state().flag[i] != Cell::kLiquid) continue;
    flux += velocity(s.state(), m, i).x;
    area += 1.0;
  }
  // Radius of the circle with the voxelized cross-section's area (removes the area error of
  // the staircase, which is erratic in r).
  const double re = std::sqrt(area / M_PI);
  const double exact = M_PI * g * std::pow(re, 4) / (8 * nu);
  return std::abs(flux - exact) / exact;
}

}  // namespace

// Staircase walls make the pipe at best first order (measured: 2.5 %, 2.2 %, 1.9 % for
// r = 4, 8, 12 against the equal-area radius); asserted: the error shrinks under refinement
// and stays below 2.5 %.
TEST(lbm_Poiseuille, PipeFluxApproachesHagenPoiseuille) {
  const double e4 = pipe_flux_error(4), e8 = pipe_flux_error(8), e12 = pipe_flux_error(12);
  std::printf("pipe flux errors r=4: %.3e r=8: %.3e r=12: %.3e\n", e4, e8, e12);
  EXPECT_LT(e8, e4);
  EXPECT_LT(e12, e8);
  EXPECT_LT(e12, 0.025);
}
