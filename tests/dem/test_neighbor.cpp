// The O(N) linked-cell search against its brute-force twin: identical, ordered pair lists.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "dem_solver/physics/neighbor.hpp"

namespace dfb::dem {
namespace {

void random_cloud(std::size_t n, double box, std::vector<Vec3>& x, std::vector<double>& r,
                  unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, box), ur(0.01, 0.03);
  x.resize(n);
  r.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = {u(rng), u(rng), 0.3 * u(rng)};
    r[k] = ur(rng);
  }
}

TEST(DemNeighbour, LinkedCellsEqualBruteForcePolydisperse) {
  std::vector<Vec3> x;
  std::vector<double> r;
  random_cloud(3000, 1.0, x, r, 7);
  PairList a, b;
  brute_force_pairs(x, r, 0.004, a);
  linked_cell_pairs(x, r, 0.004, b);
  ASSERT_GT(a.size(), 1000u);  // dense enough to exercise every neighbour cell
  EXPECT_EQ(a.i, b.i);
  EXPECT_EQ(a.j, b.j);
}

TEST(DemNeighbour, StrayGrainFarAwayDoesNotBreakTheGrid) {
  std::vector<Vec3> x;
  std::vector<double> r;
  random_cloud(500, 0.5, x, r, 3);
  x.push_back({1.0e6, -3.0e5, 2.0e4});
  r.push_back(0.02);
  x.push_back({1.0e6 + 0.01, -3.0e5, 2.0e4});  // touching the stray one
  r.push_back(0.02);
  PairList a, b;
  brute_force_pairs(x, r, 0.0, a);
  linked_cell_pairs(x, r, 0.0, b);
  EXPECT_EQ(a.i, b.i);
  EXPECT_EQ(a.j, b.j);
  EXPECT_EQ(b.i.back(), 500u);
}

TEST(DemNeighbour, SameListWhateverTheThreadCount) {
  std::vector<Vec3> x;
  std::vector<double> r;
  random_cloud(4000, 1.0, x, r, 11);
  PairList one, two;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  linked_cell_pairs(x, r, 0.002, one);
  omp_set_num_threads(2);
  linked_cell_pairs(x, r, 0.002, two);
  omp_set_num_threads(saved);
  EXPECT_EQ(one.i, two.i);
  EXPECT_EQ(one.j, two.j);
}

}  // namespace
}  // namespace dfb::dem
