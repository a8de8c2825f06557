// Verification: oblique sphere-wall impact with Coulomb friction (elastic normal, e = 1).
// Rigid-body impulse theory (e.g. Maw, Barber & Fawcett 1976; Foerster et al. 1994): a sphere
// without initial spin, impact speeds v_n (normal) and v_t (tangential),
//  - slides throughout if v_t/v_n > (7/2) mu (1 + e): v_t' = v_t - mu (1 + e) v_n,
//    r w' = (5/2) mu (1 + e) v_n;
//  - otherwise the contact point stops slipping and the sphere leaves rolling:
//    v_t' = (5/7) v_t, r w' = v_t'.
// The rebound angle follows: tan(theta') = v_t' / (e v_n).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_solver/physics/timestep.hpp"
#include "helpers.hpp"

namespace dfb::dem {
namespace {

struct Rebound {
  double vt, vn, rw;
};

Rebound impact(double vt, double vn, double mu) {
  WorldConfig cfg;
  cfg.gravity = {};
  World w(cfg);
  const double r = 0.01, m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  ContactParams p = test::elastic();
  p.friction_angle = std::atan(mu);
  const double tc = hertz_contact_time(make_contact_law(p, "t").kappa(r), m, vn);
  // Stick regime resolved: slip relaxation time (2/7) m / gamma = t_c / 200.
  p.shear_damping = (2.0 / 7.0) * m * 200.0 / tc;
  test::set_all(w, p);
  w.add_wall(Plane{{0, 0, 0}, {0, 0, 1}});
  const GrainInit g{1, {0, 0, r + 0.05 * vn * tc}, {vt, 0, -vn}, {}, r, 2500};
  w.add_grains({&g, 1});
  const double dt = tc / 2000;  // the slip relaxation needs ~10 steps
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    w.step(dt);
    if (w.grains().x[0].z < r) touched = true;
    if (touched && w.grains().x[0].z > 1.01 * r) break;
  }
  const auto& s = w.grains();
  return {s.v[0].x, s.v[0].z, r * s.w[0].y};
}

TEST(DemOblique, SlidingImpactLosesMuTimesNormalImpulse) {
  const double mu = 0.3, vn = 1.0, vt = 3.0;  // vt/vn = 3 > 7/2 mu 2 = 2.1
  const Rebound b = impact(vt, vn, mu);
  // Tolerance 0.5 %: the Coulomb force is exactly mu F_n during the whole contact, so only the
  // O(dt^2) integration error of the normal impulse enters.
  EXPECT_NEAR(b.vn, vn, 5e-3 * vn);
  EXPECT_NEAR(b.vt, vt - mu * 2 * vn, 5e-3 * vt);
  EXPECT_NEAR(b.rw, 2.5 * mu * 2 * vn, 5e-3 * 2.5 * mu * 2 * vn);
  EXPECT_NEAR(std::atan2(b.vt, b.vn), std::atan2(vt - 2 * mu * vn, vn), 5e-3);
}

TEST(DemOblique, SmallTangentialSpeedEndsRolling) {
  const double mu = 0.3, vn = 1.0, vt = 1.0;  // 1 < 2.1: sticks
  const Rebound b = impact(vt, vn, mu);
  // The viscous law cannot stick exactly: the slip decays over (2/7) m/gamma = t_c/200 and the
  // cap mu F_n vanishes at the end of contact, leaving a residual slip. 2 % covers both.
  EXPECT_NEAR(b.vt, 5.0 / 7.0 * vt, 0.02 * vt);
  EXPECT_NEAR(b.rw, b.vt, 0.02 * vt);
}

TEST(DemOblique, TransitionBetweenRollingAndSliding) {
  // The tangential restitution v_t'/v_t is 5/7 up to the transition at (7/2) mu (1+e) and
  // 1 - 2 mu v_n / v_t beyond it (continuous at the transition).
  const double mu = 0.2, vn = 1.0, crit = 3.5 * mu * 2;
  for (double ratio : {0.5, 0.9, 1.2, 2.0}) {
    const double vt = ratio * crit * vn;
    const Rebound b = impact(vt, vn, mu);
    const double expected = ratio < 1 ? 5.0 / 7.0 : 1 - 2 * mu * vn / vt;
    EXPECT_NEAR(b.vt / vt, expected, 0.02) << "ratio=" << ratio;
  }
}

}  // namespace
}  // namespace dfb::dem
