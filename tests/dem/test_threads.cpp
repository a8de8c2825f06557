// Determinism: the same run on 1 and on 2 OpenMP threads gives bit-identical state and nodal
// forces (every grain sums its pair forces in increasing partner order whatever the thread
// blocks; no floating-point atomics).
#include <gtest/gtest.h>
#include <omp.h>

#include <limits>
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

// step_n fuses each next step's predictor into the corrector pass (and Verlet keeps the
// accelerations in registers there); it must give the bits of repeated step() calls (the
// driver uses step_n, the tests mostly step), with either integrator.
class DemStepN : public ::testing::TestWithParam<Integrator> {};
INSTANTIATE_TEST_SUITE_P(Integrators, DemStepN,
                         ::testing::Values(Integrator::kGear5, Integrator::kVelocityVerlet));

TEST_P(DemStepN, StepNEqualsRepeatedSteps) {
  WorldConfig cfg;
  cfg.integrator = GetParam();
  World a(cfg), b(cfg);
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

// The pair list is rebuilt only when the grains' displacement since the build may close the
// skin; that displacement is bounded by the sum of the steps' largest increments and measured
// only when the bound reaches skin/2 (world_forces.cpp). A late rebuild would miss pairs that
// came into contact. Results do not depend on the rebuild schedule (every grain sums its
// touching pairs in partner order), so a granular gas, whose grains keep meeting new partners,
// must give the bits of the same gas whose list is rebuilt before every step (skin 0), in
// step_n calls of every length from 1 to 97 steps. (Allowing 4x the displacement before a
// rebuild fails this test.)
TEST_P(DemStepN, SkinListGivesTheBitsOfAListRebuiltEveryStep) {
  auto run = [](double skin_factor) {
    WorldConfig cfg;
    cfg.integrator = GetParam();
    cfg.gravity = {0, 0, -9.81};
    cfg.skin_factor = skin_factor;
    cfg.reorder_interval = 0;  // the sort's cells depend on the skin
    World w(cfg);
    ContactParams p = test::elastic(1e7, 0.3);
    p.damping_a = 1e-5;
    p.friction_angle = std::atan(0.5);
    p.shear_damping = 0.5;
    test::set_all(w, p);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0), ur(0.8e-3, 1.0e-3);
    std::vector<GrainInit> g;  // 8^3 grains on a 3.5 mm grid: ~6 % of the box is solid
    for (int z = 0; z < 8; ++z)
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          g.push_back({g.size(),
                       {3.5e-3 * x, 3.5e-3 * y, 3.5e-3 * z},
                       {u(rng), u(rng), u(rng)},
                       {0, 0, 100 * u(rng)},
                       ur(rng),
                       2500});
    w.add_grains(g);
    w.add_wall(Box{{-2e-3, -2e-3, -2e-3}, {27e-3, 27e-3, 27e-3}, true});
    for (std::uint64_t k = 1, done = 0; done < 4000; done += k, k = k % 97 + 1) w.step_n(k, 1e-6);
    EXPECT_GT(w.grain_contact_count(), 0u);
    return save_checkpoint(w);
  };
  const Checkpoint skin = run(0.1), every = run(0.0);
  EXPECT_TRUE(test::same_bits(skin, every));
}

// The sweep's prefetches (world_forces.cpp) change no value: a stirred 1024-grain packing with
// held external loads, prefetching (threshold 0) and not, gives the same bits; the run also
// exercises the prefetch's index arithmetic under the sanitizers (row bounds, the front's
// window at the block's end).
TEST_P(DemStepN, PrefetchChangesNoBit) {
  auto run = [](std::size_t prefetch_min) {
    WorldConfig cfg;
    cfg.prefetch_min_grains = prefetch_min;
    test::DensePacking pk = test::make_dense_packing(16, 16, 8, GetParam(), cfg);
    World& w = pk.world;
    GrainState s = w.grains();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (Vec3& v : s.v) v = {u(rng), u(rng), u(rng)};
    w.restore(s, w.node_springs(), w.nodes(), w.node_impulse(), w.internal());
    std::vector<Vec3> f(s.size()), t(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      f[k] = {1e-4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng)};
      t[k] = {1e-8 * u(rng), 1e-8 * u(rng), 1e-8 * u(rng)};
    }
    w.set_external_loads(s.id, f, t);
    for (int k = 1; k <= 20; ++k) w.step_n(k, 3e-7);  // 210 steps
    EXPECT_GT(w.grain_contact_count(), 0u);
    return save_checkpoint(w);
  };
  EXPECT_TRUE(test::same_bits(run(0), run(std::numeric_limits<std::size_t>::max())));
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
