// Bingham plastic driven by a body force between plates (bi-viscous regularization).
// Analytic (half-width h, distance s from the mid-plane, plug half-width y0 = sigma_y/(rho g)):
//   |s| <= y0: u = u_p = rho g (h - y0)^2 / (2 mu)
//   |s| >  y0: u = rho g (h^2 - s^2)/(2 mu) - sigma_y (h - |s|)/mu
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

TEST(lbm_Bingham, PlugWidthPlugSpeedAndFluxMatchAnalytic) {
  const int n = 24;
  const double h = n / 2.0, y0 = 4.0, tau_pl = 0.6, nu = (tau_pl - 0.5) * kCs2;
  const double up = 0.05, g = 2.0 * nu * up / ((h - y0) * (h - y0)), sy = g * y0;
  ModelSpec spec = lattice_spec(tau_pl, {g, 0, 0});
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = sy;
  // TRT: its steady solutions depend on Lambda only, not on tau, so the plug (tau ~ 30) next to
  // the yielded fluid (tau ~ 0.6) is not distorted. With BGK the same setup gives a spurious
  // slip at the yield surface and a plug 6 % too fast (docs/lbm.md).
  spec.collision = Collision::kTrt;
  spec.tau_max = 30.0;  // viscosity cap nu_max = 9.8 ~ 300 nu_pl: plug creep < 0.1 % of u_p
  Solver s(full_state(make_grid(1, 1, n, true, true, false), make_lattice_model(spec)), spec);
  auto profile = [&] {
    std::vector<double> u(n);
    for (int z = 0; z < n; ++z)
      u[z] = velocity(s.state(), s.model(), s.state().grid.index(0, 0, z)).x;
    return u;
  };
  double last = 0;
  for (int k = 0; k < 200; ++k) {  // until steady (change < 1e-9 per 1000 steps)
    s.advance(1000);
    const double c = profile()[n / 2];
    if (std::abs(c - last) < 1e-9) break;
    last = c;
  }
  const std::vector<double> u = profile();
  const double umax = *std::max_element(u.begin(), u.end());
  double flux = 0;
  int plug = 0;
  for (int z = 0; z < n; ++z) {
    flux += u[z];
    if (u[z] > umax * (1.0 - 1e-3)) ++plug;
  }
  const double exact_flux =
      2.0 * (up * y0 + g / (2 * nu) * (h * h * (h - y0) - (h * h * h - y0 * y0 * y0) / 3) -
             sy / nu * (h - y0) * (h - y0) / 2);
  double err = 0;
  for (int z = 0; z < n; ++z) {
    const double sabs = std::abs(z + 0.5 - h);
    const double ex = sabs <= y0 ? up : g / (2 * nu) * (h * h - sabs * sabs) - sy / nu * (h - sabs);
    err = std::max(err, std::abs(u[z] - ex));
  }
  std::printf(
      "Bingham: plug speed %.5f (exact %.5f), flux %.5f (exact %.5f), plug half-width "
      "%.1f cells (exact %.1f), max profile error %.2e, clamps high %llu\n",
      umax, up, flux, exact_flux, plug / 2.0, y0, err,
      static_cast<unsigned long long>(s.state().clamp_high));
  // Tolerances: measured errors are ~0.1 % (plug speed) and ~0.5 % (flux: midpoint sum of a
  // profile with a kink); 1 % allows for the O(dx^2) wall error. The plug edge is resolved to
  // one cell.
  EXPECT_NEAR(umax, up, 0.01 * up);
  EXPECT_NEAR(flux, exact_flux, 0.01 * exact_flux);
  EXPECT_NEAR(plug / 2.0, y0, 1.0);
  EXPECT_LT(err, 0.01 * up);
}

// Herschel-Bulkley with flow index 1 and K = mu_pl is the Bingham law: the plates flow (scalar
// path, bisection) must reproduce the Bingham one (bulk path, closed form) to 1e-6 of u_p.
TEST(lbm_Bingham, HerschelBulkleyWithUnitIndexReproducesBinghamFlow) {
  const int n = 16;
  const double h = n / 2.0, y0 = 3.0, tau_pl = 0.6, nu = (tau_pl - 0.5) * kCs2;
  const double up = 0.03, g = 2.0 * nu * up / ((h - y0) * (h - y0));
  auto run = [&](RheologyKind kind) {
    ModelSpec spec = lattice_spec(tau_pl, {g, 0, 0});
    spec.collision = Collision::kTrt;
    spec.fluid.rheology = kind;
    spec.fluid.yield_stress = g * y0;
    spec.fluid.consistency = spec.fluid.viscosity;
    spec.fluid.flow_index = 1.0;
    spec.tau_max = 30.0;
    Solver s(full_state(make_grid(1, 1, n, true, true, false), make_lattice_model(spec)), spec);
    s.advance(12000);  // not fully steady: both laws must agree along the way
    std::vector<double> u(n);
    for (int z = 0; z < n; ++z)
      u[z] = velocity(s.state(), s.model(), s.state().grid.index(0, 0, z)).x;
    return u;
  };
  const std::vector<double> b = run(RheologyKind::kBingham),
                            hb = run(RheologyKind::kHerschelBulkley);
  for (int z = 0; z < n; ++z) EXPECT_NEAR(hb[z], b[z], 1e-6 * up) << "z " << z;
  EXPECT_GT(b[n / 2], 0.5 * up);
}
