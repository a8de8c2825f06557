// Verification: coefficient of restitution of the viscoelastic Hertz law.
// (1) The reference e(delta) (restitution.cpp) against the published small-damping expansion
//     e = 1 - C1 delta + C2 delta^2 (Brilliantov et al. 1996, Ramirez et al. 1999).
// (2) Simulated sphere-wall impacts at speeds 0.05 ... 10 m/s against e(A, v) of the model.
// (3) damping_for_restitution inverts e(A, v).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_solver/physics/restitution.hpp"
#include "dem_solver/physics/timestep.hpp"
#include "helpers.hpp"

namespace dfb::dem {
namespace {

TEST(DemRestitution, ReferenceMatchesPublishedExpansion) {
  EXPECT_EQ(restitution_of_damping_number(0.0), 1.0);
  // First order: (1 - e)/delta -> C1 = 2 (5/4)^{3/5} (2/5) B(3/5, 3/2) = 1.1533 (energy loss along
  // the elastic trajectory, derived in docs/dem.md).
  EXPECT_NEAR((1 - restitution_of_damping_number(1e-3)) / 1e-3,
              kRestitutionC1 - kRestitutionC2 * 1e-3, 1e-4);
  for (double delta : {0.005, 0.01, 0.02}) {
    const double series = 1 - kRestitutionC1 * delta + kRestitutionC2 * delta * delta;
    // C1 is published to 4 digits (+-5e-5 delta). C2 = 0.7982 = (3/5) C1^2 comes from an
    // approximate theory (Ramirez et al. 1999); the exact model gives ~0.807 (fit of the values
    // here), so allow 2 % of the delta^2 term, and delta^3 for truncation.
    EXPECT_NEAR(restitution_of_damping_number(delta), series,
                5e-5 * delta + 0.02 * delta * delta + delta * delta * delta)
        << "delta=" << delta;
  }
  // Monotone decreasing, still positive for strong damping.
  double prev = 1.0;
  for (double delta : {0.1, 0.3, 1.0, 2.0}) {
    const double e = restitution_of_damping_number(delta);
    EXPECT_LT(e, prev);
    EXPECT_GT(e, 0.0);
    prev = e;
  }
}

double simulate_wall_impact(double damping_a, double v, double steps_per_contact) {
  WorldConfig cfg;
  cfg.gravity = {};
  World w(cfg);
  ContactParams p = test::elastic();
  p.damping_a = damping_a;
  test::set_all(w, p);
  w.add_wall(Plane{{0, 0, 0}, {0, 0, 1}});
  const double r = 0.01;
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const double tc = hertz_contact_time(w.law(Interaction::kGrainWall).kappa(r), m, v);
  const GrainInit g{1, {0, 0, r + 0.1 * v * tc}, {0, 0, -v}, {}, r, 2500};
  w.add_grains({&g, 1});
  const double dt = tc / steps_per_contact;
  bool touched = false;
  for (int k = 0; k < 20 * steps_per_contact; ++k) {
    w.step(dt);
    const double z = w.grains().x[0].z;
    if (z < r) touched = true;
    if (touched && z > r + 0.01 * r) break;  // separated (force is zero beyond z = r)
  }
  return w.grains().v[0].z / v;
}

TEST(DemRestitution, SimulatedImpactsFollowTheModelOverTwoDecadesOfSpeed) {
  const double r = 0.01, m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const double kappa = make_contact_law(test::elastic(), "t").kappa(r);
  const double a = damping_for_restitution(0.8, kappa, m, 1.0);  // e = 0.8 at 1 m/s
  double prev = 1.0;
  for (double v : {0.05, 0.2, 1.0, 3.0, 10.0}) {
    const double expected = restitution(a, kappa, m, v);
    const double e = simulate_wall_impact(a, v, 200);
    // 200 steps per contact: integration error of the damped impact is O(dt^2) ~ 1e-4 here;
    // 0.3 % leaves margin and is well below the variation of e over this speed range (~30 %).
    EXPECT_NEAR(e, expected, 3e-3 * expected) << "v=" << v;
    EXPECT_LT(expected, prev);  // e decreases with impact speed (viscoelastic signature)
    prev = expected;
  }
  EXPECT_NEAR(restitution(a, kappa, m, 1.0), 0.8, 1e-8);
}

TEST(DemRestitution, InverseRejectsBadInput) {
  EXPECT_THROW(damping_for_restitution(1.5, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(damping_for_restitution(0.5, 1.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_EQ(damping_for_restitution(1.0, 1.0, 1.0, 1.0), 0.0);
}

}  // namespace
}  // namespace dfb::dem
