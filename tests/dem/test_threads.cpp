// Determinism: the same run on 1 and on 2 OpenMP threads gives bit-identical state and nodal
// forces (per-pair forces gathered per grain in a fixed order; no floating-point atomics).
#include <gtest/gtest.h>
#include <omp.h>

#include "helpers.hpp"

namespace dfb::dem {
namespace {

std::pair<Checkpoint, std::vector<Vec3>> run(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  WorldConfig cfg;
  cfg.skin_factor = 1.0;  // a long pair list, so the pair loop is parallel (>= kParallelMin)
  World w(cfg);
  const double dt = test::make_net_scene(w, 1500, 5);
  test::run_exchanges(w, 12, 25, dt);
  omp_set_num_threads(saved);
  EXPECT_GT(w.node_contact_count(), 0u);
  EXPECT_GT(w.grain_contact_count(), 0u);
  EXPECT_GE(w.pairs().size(), 1024u);
  return {save_checkpoint(w), w.node_forces()};
}

TEST(DemThreads, OneAndTwoThreadsAreBitIdentical) {
  const auto one = run(1);
  const auto two = run(2);
  EXPECT_TRUE(test::same_bits(one.first, two.first));
  EXPECT_TRUE(test::same_bits(one.second, two.second));
}

}  // namespace
}  // namespace dfb::dem
