// Grain generation: count, volume, no overlap, inside the region, seeded, dense sub-region.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_solver/physics/generate.hpp"

namespace dfb::dem {
namespace {

GenerationSpec spec() {
  GenerationSpec s;
  s.region = {{0, 0, 0}, {1, 0.5, 0.5}};
  s.count = 800;
  s.r_min = 0.01;
  s.r_max = 0.025;
  s.density = 3500;
  s.first_id = 100;
  return s;
}

TEST(DemGenerate, CountInsideNonOverlappingAndInRange) {
  std::mt19937_64 rng(42);
  const auto g = generate_grains(spec(), rng);
  ASSERT_EQ(g.size(), 800u);
  for (std::size_t a = 0; a < g.size(); ++a) {
    EXPECT_EQ(g[a].id, 100 + a);
    EXPECT_GE(g[a].radius, 0.01);
    EXPECT_LE(g[a].radius, 0.025);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(g[a].x[k] - g[a].radius, 0.0);
      EXPECT_LE(g[a].x[k] + g[a].radius, spec().region.hi[k]);
    }
    for (std::size_t b = a + 1; b < g.size(); ++b)
      ASSERT_GE(norm(g[a].x - g[b].x), g[a].radius + g[b].radius);
  }
}

TEST(DemGenerate, SeededAndRngStateRoundTrips) {
  std::mt19937_64 r1(5), r2(5);
  const auto a = generate_grains(spec(), r1);
  const auto b = generate_grains(spec(), r2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].x, b[k].x);
  const std::string saved = save_rng(r1);
  std::mt19937_64 r3;
  load_rng(r3, saved);
  EXPECT_EQ(r1(), r3());
}

TEST(DemGenerate, SolidVolumeIsReachedWithinOneGrain) {
  GenerationSpec s = spec();
  s.count = 0;
  s.solid_volume = 0.01;
  std::mt19937_64 rng(1);
  const auto g = generate_grains(s, rng);
  double v = 0;
  for (const auto& x : g) v += 4.0 / 3.0 * std::numbers::pi * std::pow(x.radius, 3);
  EXPECT_GE(v, 0.01);
  EXPECT_LT(v, 0.01 + 4.0 / 3.0 * std::numbers::pi * std::pow(0.025, 3));
}

TEST(DemGenerate, DenseSubRegionGetsItsShare) {
  GenerationSpec s = spec();
  s.dense_region = Box{{0.8, 0, 0}, {1.0, 0.5, 0.5}};
  s.dense_fraction = 0.4;  // 40 % of grains in 20 % of the volume: twice the mean concentration
  std::mt19937_64 rng(9);
  const auto g = generate_grains(s, rng);
  std::size_t front = 0;
  for (const auto& x : g) front += x.x.x >= 0.8;
  EXPECT_GE(front, 320u);  // the 320 assigned there, plus any of the rest falling there
}

TEST(DemGenerate, ErrorsNameTheProblem) {
  GenerationSpec s = spec();
  s.r_min = -1;
  std::mt19937_64 rng(1);
  EXPECT_THROW(generate_grains(s, rng), std::invalid_argument);
  s = spec();
  s.count = 100000;  // cannot fit
  s.max_attempts = 50;
  try {
    generate_grains(s, rng);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("enlarge the region"), std::string::npos);
  }
}

}  // namespace
}  // namespace dfb::dem
