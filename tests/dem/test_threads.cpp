// Determinism: the same run on 1 and on 2 OpenMP threads gives bit-identical state and nodal
// forces (every grain sums its pair forces in increasing partner order whatever the thread
// blocks; no floating-point atomics).
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "dense_packing.hpp"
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

// The wall loads too: the box's six faces touch grains of both thread blocks of a 1024-grain
// packing (stirred, so the contacts change); each face sums its contacts in grain order
// whatever the blocks (world_walls.cpp). Before 2026-12-14 the blocks' per-wall sums were added,
// and the loads differed by round-off between one and two threads.
TEST(DemThreads, WallLoadsAreBitIdenticalOnOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    test::DensePacking pk = test::make_dense_packing(16, 16, 8);
    World& w = pk.world;
    GrainState s = w.grains();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);  // m/s: the impact speed of dt's scale
    for (Vec3& v : s.v) v = {u(rng), u(rng), u(rng)};
    w.restore(s, w.node_springs(), w.nodes(), w.node_impulse(), w.internal());
    w.step_n(300, 3e-7);  // below the packing's recommended Gear step, 3.6e-7 s
    return std::pair{save_checkpoint(w), w.wall_loads()[0].normal_impulse};
  };
  const auto [one, pressed] = run(1);
  const Checkpoint two = run(2).first;
  omp_set_num_threads(saved);
  ASSERT_EQ(one.grain_id.size(), 1024u);  // kParallelMin: two threads run two blocks
  EXPECT_GT(pressed, 0.0);                // the walls were pressed: the loads are not all zero
  EXPECT_TRUE(test::same_bits(one.wall_data, two.wall_data));
  EXPECT_TRUE(test::same_bits(one, two));
}

}  // namespace
}  // namespace dfb::dem
