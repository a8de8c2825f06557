// Unit tests of parameter validation and the contact-law parts, on values checkable by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "dem_solver/physics/contact.hpp"
#include "dem_solver/physics/world.hpp"

namespace dfb::dem {
namespace {

using ::testing::HasSubstr;

TEST(DemParams, RejectsPoissonRatioWithNameValueAndRange) {
  ContactParams p;
  p.poisson_ratio = 0.7;
  try {
    make_contact_law(p, "grain_grain");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("grain_grain.poisson_ratio = 0.7"));
    EXPECT_THAT(e.what(), HasSubstr("(-1, 0.5)"));
  }
}

TEST(DemParams, RejectsNegativeDampingAndNaNModulus) {
  ContactParams p;
  p.damping_a = -1.0;
  EXPECT_THROW(make_contact_law(p, "x"), std::invalid_argument);
  p = {};
  p.youngs_modulus = std::nan("");
  EXPECT_THROW(make_contact_law(p, "x"), std::invalid_argument);
  p = {};
  p.friction_angle = 2.0;  // > pi/2
  EXPECT_THROW(make_contact_law(p, "x"), std::invalid_argument);
}

TEST(DemParams, WorldValidatesWhenSetAndRefusesSpringForGrainPairs) {
  World w;
  ContactParams p;
  p.youngs_modulus = -5.0;
  try {
    w.set_contact_params(Interaction::kGrainWall, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("grain_wall.youngs_modulus = -5"));
  }
  p = {};
  p.tangential = TangentialModel::kSpring;
  EXPECT_THROW(w.set_contact_params(Interaction::kGrainGrain, p), std::invalid_argument);
  EXPECT_NO_THROW(w.set_contact_params(Interaction::kGrainNode, p));
}

TEST(DemContact, HertzPrefactorIsThePapers) {
  ContactParams p;
  p.youngs_modulus = 3.0e9;
  p.poisson_ratio = 0.5 * std::sqrt(2.0) * 0.0;  // nu = 0: kappa = (2/3) E sqrt(r)
  const ContactLaw law = make_contact_law(p, "t");
  EXPECT_DOUBLE_EQ(law.kappa(0.04), 2.0e9 * 0.2);
  // F = kappa xi^{3/2}: xi = 1e-4 -> 1e-6 * 4e8 = 400 N
  EXPECT_NEAR(hertz_normal_force(law, 0.04, 1e-4, 0.0), 400.0, 1e-9);
}

TEST(DemContact, DampingAddsAndForceNeverAttracts) {
  ContactParams p;
  p.poisson_ratio = 0.0;
  p.youngs_modulus = 1.5;  // kappa = sqrt(r_eff) = 1 for r_eff = 1
  p.damping_a = 0.1;
  const ContactLaw law = make_contact_law(p, "t");
  // xi = 0.04: xi^{3/2} = 0.008, A sqrt(xi) xidot = 0.1 * 0.2 * 1 = 0.02
  EXPECT_NEAR(hertz_normal_force(law, 1.0, 0.04, 1.0), 0.028, 1e-15);
  EXPECT_EQ(hertz_normal_force(law, 1.0, 0.04, -10.0), 0.0);
}

TEST(DemContact, ViscousTangentialIsCappedByCoulomb) {
  ContactParams p;
  p.shear_damping = 10.0;
  p.friction_angle = std::atan(0.5);
  const ContactLaw law = make_contact_law(p, "t");
  const Vec3 slow = viscous_tangential_force(law, {0.01, 0, 0}, 100.0);
  EXPECT_NEAR(slow.x, -0.1, 1e-15);  // gamma u_t < mu F_n
  const Vec3 fast = viscous_tangential_force(law, {0, 30.0, 0}, 100.0);
  EXPECT_NEAR(fast.y, -50.0, 1e-12);  // mu F_n
}

TEST(DemContact, SpringGrowsIsCappedAndReleasesAtLimit) {
  ContactParams p;
  p.spring_stiffness = 100.0;
  p.spring_limit = 0.05;
  p.friction_angle = std::atan(1.0);
  const ContactLaw law = make_contact_law(p, "t");
  Vec3 zeta{};
  const Vec3 n{0, 0, 1};
  Vec3 f = spring_tangential_force(law, n, {1.0, 0, 0}, 10.0, 0.01, zeta);
  EXPECT_NEAR(zeta.x, 0.01, 1e-15);
  EXPECT_NEAR(f.x, -1.0, 1e-12);  // k zeta = 1 < mu F_n = 10
  for (int k = 0; k < 3; ++k) f = spring_tangential_force(law, n, {1.0, 0, 0}, 5.0, 0.01, zeta);
  EXPECT_NEAR(f.x, -4.0, 1e-12);  // zeta = 0.04: k zeta = 4 < 5
  f = spring_tangential_force(law, n, {1.0, 0, 0}, 3.0, 0.005, zeta);
  EXPECT_NEAR(f.x, -3.0, 1e-12);  // capped at mu F_n = 3
  f = spring_tangential_force(law, n, {1.0, 0, 0}, 3.0, 0.01, zeta);
  EXPECT_EQ(zeta.x, 0.0);  // |zeta| = 0.055 > 0.05: released
  EXPECT_EQ(f.x, 0.0);
}

TEST(DemContact, SpringIsRotatedIntoTheTangentPlaneKeepingItsLength) {
  ContactParams p;
  const ContactLaw law = make_contact_law(p, "t");
  Vec3 zeta{0.01, 0, 0};
  const Vec3 n = Vec3{1, 0, 1} * (1.0 / std::sqrt(2.0));
  spring_tangential_force(law, n, {}, 1.0, 0.0, zeta);
  EXPECT_NEAR(norm(zeta), 0.01, 1e-15);
  EXPECT_NEAR(dot(zeta, n), 0.0, 1e-15);
}

TEST(DemContact, PairForceAndTorquesObeyActionReaction) {
  ContactParams p;
  p.damping_a = 1e-4;
  p.rolling_damping = 1.0;
  p.rolling_friction = 0.1;
  const ContactLaw law = make_contact_law(p, "t");
  const ContactGeometry g{{0, 0, 1}, 1e-4, 0.05, 0.1, 0.1};
  const ContactKinematics k{{0.1, 0, -0.5}, {0, 2, 1}, {0, 0.2, 0.5}, {1, 0, 0}};
  const ContactResult r = evaluate_contact(law, g, k, 1e-5, nullptr);
  EXPECT_GT(r.normal_force, 0.0);
  // Angular momentum about the contact point is conserved: T_i + T_j + lever arms = 0.
  const Vec3 ci{0, 0, 0.1}, cj{0, 0, -0.1};  // centres relative to the contact point
  const Vec3 total = r.torque_i + r.torque_j + cross(ci, r.force) + cross(cj, -r.force);
  EXPECT_NEAR(norm(total), 0.0, 1e-9 * norm(r.force));
}

}  // namespace
}  // namespace dfb::dem
