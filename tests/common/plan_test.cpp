// Unit tests of the window arithmetic (common/coupling/plan.hpp).
#include "common/coupling/plan.hpp"

#include <gtest/gtest.h>

namespace {
using namespace dfb::coupling;

TEST(Plan, LbmStepSetsTheWindow) {
  PlanInput in;
  in.duration = 1.0;
  in.lbm = StableStep{1e-3, "Mach"};
  in.dem = StableStep{1.5e-5, "Hertz"};
  in.window_lbm_steps = 2;
  Plan p = make_plan(in);
  EXPECT_DOUBLE_EQ(p.window_dt, 2e-3);
  EXPECT_EQ(p.windows, 500u);
  EXPECT_EQ(p.lbm.steps_per_interval, 2u);
  // 2e-3 / 1.5e-5 = 133.3 -> 134 DEM steps, each below the stable step
  EXPECT_EQ(p.dem.steps_per_interval, 134u);
  EXPECT_LE(p.dem.dt, 1.5e-5);
  EXPECT_LE(p.dem.margin(), 1.0);
}

TEST(Plan, DemShellExchangesSubdivideTheWindow) {
  PlanInput in;
  in.duration = 0.1;
  in.lbm = StableStep{1e-3, "Mach"};
  in.dem = StableStep{1e-5, "Hertz"};
  in.shell = StableStep{3e-6, "CFL"};
  in.dem_steps_per_exchange = 10;
  Plan p = make_plan(in);
  EXPECT_EQ(p.exchanges, 10u);  // 1e-3 / (10 * 1e-5)
  EXPECT_EQ(p.dem.steps_per_interval, 10u);
  EXPECT_EQ(p.shell.steps_per_interval, 34u);  // 1e-4 / 3e-6 = 33.3
  EXPECT_LE(p.shell.dt, 3e-6);
}

TEST(Plan, ExactMultiplesAreNotRoundedUp) {
  PlanInput in;
  in.duration = 0.3;  // 0.3 / 0.1 is 2.9999999999999996 in floating point
  in.window = 0.1;
  in.dem = StableStep{0.1 / 3, "x"};
  Plan p = make_plan(in);
  EXPECT_EQ(p.windows, 3u);
  EXPECT_EQ(p.dem.steps_per_interval, 3u);
}

// Times come from integers: after 10^7 windows the time is one rounded product, while a running
// sum of 0.1 s has drifted by far more than 1e-6 s.
TEST(Plan, TimeFromIntegersDoesNotDrift) {
  Plan p;
  p.window_dt = 0.1;
  p.exchanges = 3;
  const std::uint64_t n = 10'000'000;
  EXPECT_EQ(p.time(n), 1e6);
  double sum = 0;
  for (std::uint64_t i = 0; i < n; ++i) sum += 0.1;
  EXPECT_GT(std::abs(sum - 1e6), 1e-6);  // the running sum drifts; the product does not
  EXPECT_DOUBLE_EQ(p.time(5, 1), (5 + 1.0 / 3) * 0.1);
}

TEST(Plan, RefusesImpossiblePlans) {
  PlanInput in;
  in.duration = 1;
  EXPECT_THROW(make_plan(in), std::invalid_argument);  // no solver
  in.dem = StableStep{0, "x"};
  EXPECT_THROW(make_plan(in), std::invalid_argument);  // zero step
  in.dem = StableStep{1e-3, "x"};
  in.window = 1e7;
  EXPECT_THROW(make_plan(in), std::invalid_argument);  // 1e10 steps per window
}

}  // namespace
