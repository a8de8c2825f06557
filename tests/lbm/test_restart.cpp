// Restart equivalence: run straight through vs. stop, copy the State (what a checkpoint holds),
// restore into a fresh Solver and continue. Everything must be bit-identical.
#include <gtest/gtest.h>

#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

TEST(lbm_Restart, SaveRestoreContinueIsBitIdentical) {
  ModelSpec spec = lattice_spec(0.6, {1e-4, 0, -2e-4});
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = 1e-5;
  const LatticeModel m = make_lattice_model(spec);
  const State init = dam_break_state(m, 24, 6, 16, 8, 10);
  const GrainState grains[1] = {{3, 1.5, {5, 3, 5}, {0.01, 0, 0}, {0, 0.01, 0}}};
  auto window = [&](Solver& s) {
    s.set_grains(grains);
    s.advance(15);
    return s.window_loads();
  };
  Solver straight(init, spec);
  for (int w = 0; w < 2; ++w) window(straight);
  const State checkpoint = straight.state();  // the plain arrays a driver writes out
  std::vector<GrainLoad> l1;
  for (int w = 0; w < 2; ++w) l1 = window(straight);

  Solver resumed(init, spec);
  resumed.restore(checkpoint);
  std::vector<GrainLoad> l2;
  for (int w = 0; w < 2; ++w) l2 = window(resumed);
  EXPECT_TRUE(same_state(straight.state(), resumed.state()));
  ASSERT_EQ(l1.size(), 1u);
  EXPECT_EQ(std::memcmp(&l1[0], &l2[0], sizeof(GrainLoad)), 0);
  EXPECT_GT(straight.state().step, 50);
}
