// Determinism: the same run on 1 and on 2 OpenMP threads gives bit-identical state and nodal
// forces (every grain sums its pair forces in increasing partner order whatever the thread
// blocks; no floating-point atomics).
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

// step_n fuses each next step's predictor into the corrector pass; it must give the bits of
// repeated step() calls (the driver uses step_n, the tests mostly step).
TEST(DemThreads, StepNEqualsRepeatedSteps) {
  World a, b;
  const double dt = test::make_net_scene(a, 1500, 5);
  test::make_net_scene(b, 1500, 5);
  const double side = std::get<Box>(a.walls()[0]).hi.x;
  for (int k = 0; k < 12; ++k) {
    a.begin_exchange(test::net_nodes(side, a.time()));
    b.begin_exchange(test::net_nodes(side, b.time()));
    for (int s = 0; s < 25; ++s) a.step(dt);
    b.step_n(25, dt);
  }
  EXPECT_GT(a.grain_contact_count(), 0u);
  EXPECT_TRUE(test::same_bits(save_checkpoint(a), save_checkpoint(b)));
  EXPECT_TRUE(test::same_bits(a.node_forces(), b.node_forces()));
}

}  // namespace
}  // namespace dfb::dem
