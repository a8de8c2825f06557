// Verification: undamped, frictionless Hertz impacts against the closed form (Johnson 1985):
// maximum overlap, maximum force, contact duration, sphere-sphere and sphere-wall, both
// integrators. Tolerance 1 % (issue #5); the measured error must also shrink with dt.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem_solver/physics/timestep.hpp"
#include "helpers.hpp"

namespace dfb::dem {
namespace {

struct Impact {
  double max_overlap = 0.0, duration = 0.0;
};

// Runs until separation; the duration uses linear interpolation of the overlap at entry and
// exit (overlap ~ v t there), so its error is O(dt^2), not O(dt).
Impact run(bool wall, Integrator integ, double steps_per_contact, double v, double tc) {
  WorldConfig cfg;
  cfg.gravity = {};
  cfg.integrator = integ;
  World w(cfg);
  test::set_all(w, test::elastic());
  const double r = 0.01, gap = 0.25 * v * tc;  // start a quarter contact time away
  if (wall) {
    w.add_wall(Plane{{0, 0, 0}, {0, 0, 1}});
    const GrainInit g{1, {0, 0, r + gap}, {0, 0, -v}, {}, r, 2500};
    w.add_grains({&g, 1});
  } else {
    const GrainInit g[2] = {{1, {0, 0, r + 0.5 * gap}, {0, 0, -0.5 * v}, {}, r, 2500},
                            {2, {0, 0, -r - 0.5 * gap}, {0, 0, 0.5 * v}, {}, r, 2500}};
    w.add_grains(g);
  }
  auto overlap = [&] {
    const auto& s = w.grains();
    return wall ? r - s.x[0].z : 2 * r - norm(s.x[0] - s.x[1]);
  };
  const double dt = tc / steps_per_contact;
  Impact out;
  double prev = overlap(), t_in = -1, t_out = -1;
  for (int k = 0; k < 10 * steps_per_contact && t_out < 0; ++k) {
    w.step(dt);
    const double o = overlap();
    out.max_overlap = std::max(out.max_overlap, o);
    if (prev <= 0 && o > 0) t_in = w.time() - dt * o / (o - prev);
    if (prev > 0 && o <= 0) t_out = w.time() - dt * o / (o - prev);
    prev = o;
  }
  out.duration = t_out - t_in;
  return out;
}

struct Case {
  bool wall;
  Integrator integ;
};

class DemHertzImpact : public ::testing::TestWithParam<Case> {};

TEST_P(DemHertzImpact, OverlapForceDurationWithinOnePercentAndConverging) {
  const auto [wall, integ] = GetParam();
  const double r = 0.01, m = 2500 * 4.0 / 3.0 * M_PI * r * r * r, v = 1.0;
  const ContactLaw law = make_contact_law(test::elastic(), "t");
  const double m_eff = wall ? m : m / 2, kappa = law.kappa(wall ? r : r / 2);
  const double xi = hertz_max_overlap(kappa, m_eff, v), fmax = hertz_max_force(kappa, m_eff, v),
               tc = hertz_contact_time(kappa, m_eff, v);
  double prev_err = 1e300;
  for (double n : {25.0, 50.0, 100.0, 200.0}) {
    const Impact im = run(wall, integ, n, v, tc);
    const double e_xi = std::abs(im.max_overlap / xi - 1);
    const double e_f = std::abs(kappa * std::pow(im.max_overlap, 1.5) / fmax - 1);
    const double e_t = std::abs(im.duration / tc - 1);
    if (n >= 50) {  // 50 steps per contact is the recommended resolution (safety 0.02)
      EXPECT_LT(e_xi, 0.01) << "n=" << n;
      EXPECT_LT(e_f, 0.01) << "n=" << n;
      EXPECT_LT(e_t, 0.01) << "n=" << n;
    }
    const double err = std::max({e_xi, e_t});
    // Converging: each halving of dt must not increase the error (floor 1e-7: sampling of the
    // peak and round-off).
    EXPECT_TRUE(err <= prev_err || err < 1e-7)
        << "n=" << n << " err=" << err << " prev=" << prev_err;
    prev_err = err;
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, DemHertzImpact,
    ::testing::Values(Case{false, Integrator::kGear5}, Case{true, Integrator::kGear5},
                      Case{false, Integrator::kVelocityVerlet},
                      Case{true, Integrator::kVelocityVerlet}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return std::string(param_info.param.wall ? "SphereWall" : "SphereSphere") +
             (param_info.param.integ == Integrator::kGear5 ? "Gear" : "Verlet");
    });

}  // namespace
}  // namespace dfb::dem
