// Decaying 2D Taylor-Green vortex on the plain box kernel: the velocity amplitude decays as
// exp(-2 nu k^2 t); the measured nu must be within 1 % of c_s^2 (tau - 1/2).
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

namespace {

double measured_viscosity(double tau, Collision c) {
  const int n = 48;
  const double k = 2 * M_PI / n, u0 = 0.01;
  ModelSpec spec = lattice_spec(tau);
  spec.collision = c;
  const LatticeModel m = make_lattice_model(spec);
  State st = full_state(make_grid(n, n, 1, true, true, true), m);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double X = x + 0.5, Y = y + 0.5;
      const double p = -u0 * u0 / 4 * (std::cos(2 * k * X) + std::cos(2 * k * Y));
      set_equilibrium(
          st, st.grid.index(x, y, 0), 1.0 + 3.0 * p,
          {-u0 * std::cos(k * X) * std::sin(k * Y), u0 * std::sin(k * X) * std::cos(k * Y), 0});
    }
  Solver s(st, spec);
  EXPECT_EQ(s.kernel(), Kernel::kPlainBox);
  auto amplitude = [&] {
    double e = 0;
    for (std::size_t i = 0; i < s.state().grid.cells(); ++i) {
      const Vec3 u = velocity(s.state(), s.model(), i);
      e += u.x * u.x + u.y * u.y;
    }
    return std::sqrt(e);
  };
  const double nu = (tau - 0.5) * kCs2;
  const int t1 = 20, t2 = t1 + int(0.5 / (nu * k * k));  // about one e-fold of the amplitude
  s.advance(t1);
  const double a1 = amplitude();
  s.advance(t2 - t1);
  const double a2 = amplitude();
  return std::log(a1 / a2) / (2 * k * k * (t2 - t1));
}

}  // namespace

TEST(lbm_TaylorGreen, ViscosityWithinOnePercentBgk) {
  for (double tau : {0.6, 0.8, 1.2}) {
    const double nu = (tau - 0.5) * kCs2, m = measured_viscosity(tau, Collision::kBgk);
    std::printf("Taylor-Green BGK tau=%.2f: nu measured %.6f expected %.6f (%.3f %%)\n", tau, m, nu,
                100 * (m - nu) / nu);
    EXPECT_NEAR(m, nu, 0.01 * nu);
  }
}

TEST(lbm_TaylorGreen, ViscosityWithinOnePercentTrt) {
  const double tau = 0.7, nu = (tau - 0.5) * kCs2;
  EXPECT_NEAR(measured_viscosity(tau, Collision::kTrt), nu, 0.01 * nu);
}
