// Restart equivalence: run straight through vs. save -> restore into a fresh World -> continue
// gives bit-identical state (grains incl. Gear derivatives, springs, nodes, impulses, clock).
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace dfb::dem {
namespace {

TEST(DemCheckpoint, SaveRestoreContinueEqualsStraightRunBitForBit) {
  World straight;
  const double dt = test::make_net_scene(straight, 300, 17);
  test::run_exchanges(straight, 20, 25, dt);
  const Checkpoint mid = save_checkpoint(straight);
  ASSERT_GT(straight.node_contact_count(), 0u) << "scene must exercise the springs";
  ASSERT_GT(straight.grain_contact_count(), 0u);
  ASSERT_FALSE(mid.spring_key.empty());
  // Half way through an exchange interval, too (impulses and node motion in flight).
  for (int s = 0; s < 10; ++s) straight.step(dt);
  const Checkpoint mid2 = save_checkpoint(straight);
  for (int s = 0; s < 15; ++s) straight.step(dt);
  test::run_exchanges(straight, 20, 25, dt);

  World resumed;
  test::make_net_scene(resumed, 300, 17);  // same scene (parameters, walls); state replaced
  restore_checkpoint(resumed, mid2);
  EXPECT_TRUE(test::same_bits(save_checkpoint(resumed), mid2));
  for (int s = 0; s < 15; ++s) resumed.step(dt);
  test::run_exchanges(resumed, 20, 25, dt);
  EXPECT_TRUE(test::same_bits(save_checkpoint(straight), save_checkpoint(resumed)));
  EXPECT_EQ(straight.node_forces().size(), resumed.node_forces().size());
  EXPECT_TRUE(test::same_bits(straight.node_forces(), resumed.node_forces()));
  (void)mid;
}

TEST(DemCheckpoint, InconsistentLengthsAreRejected) {
  World w;
  test::make_net_scene(w, 20, 1);
  Checkpoint cp = save_checkpoint(w);
  cp.grain_vectors.pop_back();
  EXPECT_THROW(restore_checkpoint(w, cp), std::invalid_argument);
}

}  // namespace
}  // namespace dfb::dem
