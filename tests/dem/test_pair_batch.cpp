// The batched grain-grain law (pair_batch.hpp, what the force sweep runs) against the scalar
// law evaluate_contact (contact_impl.hpp, which the closed-form Hertz, restitution and oblique
// impact tests check), lane by lane, for random touching pairs with spin, with and without
// rolling resistance, and for the law's corner cases (no slip, separating faster than the
// damping allows, sliding at the Coulomb cap).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem_solver/physics/contact.hpp"
#include "dem_solver/physics/pair_batch.hpp"

namespace dfb::dem {
namespace {

ContactLaw law_for_test(bool rolling) {
  ContactParams p;
  p.youngs_modulus = 5e6;
  p.poisson_ratio = 0.3;
  p.friction_angle = std::atan(0.5);
  p.damping_a = 2e-4;
  p.shear_damping = 0.8;
  if (rolling) {
    p.rolling_damping = 1e-4;
    p.rolling_friction = 0.1;
  }
  return make_contact_law(p, "test");
}

struct Pair {
  Vec3 xi, xj, vi, vj, wi, wj;
  double ri = 0, rj = 0;
};

ContactResult scalar_law(const ContactLaw& law, const Pair& q) {
  const Vec3 d = q.xi - q.xj;
  const double dist = norm(d), reff = q.ri * q.rj / (q.ri + q.rj);
  const ContactGeometry g{d * (1.0 / dist), q.ri + q.rj - dist, reff, q.ri, q.rj};
  return evaluate_contact(law, g, {q.vi, q.wi, q.vj, q.wj}, 1e-6, nullptr);
}

void fill(PairBatch& b, int e, const Pair& q) {
  const Vec3 d = q.xi - q.xj;
  b.set_geometry(e, d, norm2(d), q.ri, q.rj);
  b.set_motion(e, q.vi, q.wi, q.vj, q.wj);
}

// Round-off only: the two codes order a few sums differently (|F| ~ 1e-2..1 N here, double
// precision, a few dozen operations): 1e-12 of the contact's force scale, torques of the force
// scale times the radius. A wrong sign, arm or missing term is off by O(1).
void expect_close(const ContactResult& r, const PairBatch& b, int e, double radius) {
  const double fs = std::max(norm(r.force), 1e-30) * 1e-12, ts = fs * radius;
  EXPECT_LE(norm(b.force(e) - r.force), fs) << "lane " << e;
  EXPECT_LE(norm(b.torque_i(e) - r.torque_i), ts) << "lane " << e;
  EXPECT_LE(norm(b.torque_j(e) - r.torque_j), ts) << "lane " << e;
}

Pair random_pair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), rad(0.001, 0.003), ov(0.001, 0.03);
  Pair q;
  q.ri = rad(rng);
  q.rj = rad(rng);
  Vec3 n{u(rng), u(rng), u(rng)};
  n = n * (1.0 / norm(n));
  q.xi = {u(rng), u(rng), u(rng)};
  q.xj = q.xi - n * ((q.ri + q.rj) * (1.0 - ov(rng)));
  q.vi = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
  q.vj = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
  q.wi = {50 * u(rng), 50 * u(rng), 50 * u(rng)};
  q.wj = {50 * u(rng), 50 * u(rng), 50 * u(rng)};
  return q;
}

TEST(DemPairBatch, LanesMatchTheScalarLawForRandomPairs) {
  for (bool rolling : {false, true}) {
    const ContactLaw law = law_for_test(rolling);
    std::mt19937_64 rng(rolling ? 7 : 3);
    for (int m : {1, 5, 8, 13, 32}) {  // full and partial vectors (the padding)
      PairBatch b;
      std::vector<Pair> pairs;
      for (int e = 0; e < m; ++e) {
        pairs.push_back(random_pair(rng));
        fill(b, e, pairs.back());
      }
      b.m = m;
      b.evaluate(law);
      for (int e = 0; e < m; ++e) expect_close(scalar_law(law, pairs[e]), b, e, pairs[e].ri);
    }
  }
}

TEST(DemPairBatch, CornerCasesOfTheLaw) {
  const ContactLaw law = law_for_test(true);
  Pair head_on;  // no slip, no spin: normal force only, no torque
  head_on.ri = head_on.rj = 0.002;
  head_on.xj = {-0.0039, 0, 0};
  head_on.vi = {-0.05, 0, 0};
  Pair separating = head_on;  // the damping would pull: clamped at zero, no force at all
  separating.vi = {1e3, 0, 0};
  Pair sliding = head_on;  // fast tangential slip: Coulomb cap mu F_n
  sliding.vi = {0, 50.0, 0};
  PairBatch b;
  fill(b, 0, head_on);
  fill(b, 1, separating);
  fill(b, 2, sliding);
  b.m = 3;
  b.evaluate(law);
  EXPECT_GT(b.fx[0], 0.0);
  EXPECT_EQ(b.fy[0], 0.0);
  EXPECT_EQ(b.fz[0], 0.0);
  EXPECT_EQ(norm(b.torque_i(0)), 0.0);
  EXPECT_EQ(norm(b.force(1)), 0.0);
  EXPECT_EQ(norm(b.torque_i(1)), 0.0);
  // Sliding: tangential force opposes the slip at exactly mu times the normal force.
  EXPECT_NEAR(-b.fy[2] / b.fx[2], law.mu, 1e-12 * law.mu);
  for (int e = 0; e < 3; ++e)
    expect_close(scalar_law(law, e == 0 ? head_on : (e == 1 ? separating : sliding)), b, e, 0.002);
}

}  // namespace
}  // namespace dfb::dem
