// Spatial reordering of the grain rows (WorldConfig::reorder_interval): rows follow space, ids
// stay the identity (state and springs keyed by id survive), the physics is the same up to the
// round-off of a different summation order, and restarts and thread counts stay bit-identical
// across reorders.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "dem_solver/physics/generate.hpp"
#include "helpers.hpp"

namespace dfb::dem {
namespace {

double mean_row_gap(const World& w) {
  const GrainState& g = w.grains();
  double sum = 0;
  for (std::size_t k = 1; k < g.size(); ++k) sum += norm(g.x[k] - g.x[k - 1]);
  return sum / static_cast<double>(g.size() - 1);
}

std::map<std::uint64_t, Vec3> by_id(const World& w, bool velocity) {
  std::map<std::uint64_t, Vec3> out;
  for (std::size_t k = 0; k < w.grains().size(); ++k)
    out[w.grains().id[k]] = velocity ? w.grains().v[k] : w.grains().x[k];
  return out;
}

TEST(DemReorder, RowsFollowSpaceAndIdsStayTheIdentity) {
  WorldConfig cfg;
  cfg.reorder_interval = 10;
  World w(cfg);
  const double dt = test::make_net_scene(w, 1500, 5);
  // generate_grains places the largest first: rows in random spatial order
  const double gap0 = mean_row_gap(w);
  const auto x0 = by_id(w, false);
  w.begin_exchange(test::net_nodes(std::get<Box>(w.walls()[0]).hi.x, 0.0));
  w.step_n(1, dt);  // step 0 reorders first
  const double gap1 = mean_row_gap(w);
  std::cout << "[reorder] mean distance between consecutive rows " << gap0 << " -> " << gap1
            << " m\n";
  // Slab order of cells of one diameter: consecutive rows are mostly neighbours (mean gap
  // of a few diameters, 2 r = 0.01 m here, the jumps back at the ends of cell rows included:
  // measured 0.026 m) against a third of the box (~0.1 m) before.
  EXPECT_LT(gap1, 0.35 * gap0);
  ASSERT_EQ(w.grains().size(), x0.size());
  for (std::size_t k = 0; k < w.grains().size(); ++k) {
    const std::uint64_t id = w.grains().id[k];
    ASSERT_EQ(w.index_of(id), k);
    // one step moved the grain by ~v dt = 1e-5 m at most
    EXPECT_LT(norm(w.grains().x[k] - x0.at(id)), 1e-4);
  }
}

// The order's contract (world_order.cpp): cells of edge 2 r_max (1 + skin factor), the box's
// longest axis slowest. A list pair's grains are in neighbouring cells, so the rows between
// them lie in the first one's slab and the next: the rows of a pair are fewer apart than the
// grains of the two most populated neighbouring slabs (measured: 110 rows apart at most
// against the bound of 187, of 3000 rows). The former Morton order fails this test (checked),
// its first split putting some partners about half the rows apart.
TEST(DemReorder, PairPartnersAreWithinTwoSlabsOfRows) {
  WorldConfig cfg;
  cfg.reorder_interval = 1;
  cfg.gravity = {0, 0, 0};
  World w(cfg);
  test::set_all(w, test::elastic(1e7));
  GenerationSpec g;  // longest along y: the slabs are across y
  g.region = {{0, 0, 0}, {0.06, 0.24, 0.04}};
  g.count = 3000;
  g.r_min = 0.002;
  g.r_max = 0.003;
  g.density = 2500;
  std::mt19937_64 rng(3);
  w.add_grains(generate_grains(g, rng));
  w.step_n(1, 1e-7);  // step 0 sorts, then the list is built
  const GrainState& s = w.grains();
  double rmax = 0, lo = s.x[0].y;
  for (std::size_t k = 0; k < s.size(); ++k) {
    rmax = std::max(rmax, s.radius[k]);
    lo = std::min(lo, s.x[k].y);
  }
  const double h = 2 * rmax * (1 + cfg.skin_factor);
  std::map<long, std::size_t> per_slab;
  std::vector<long> slab(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    slab[k] = static_cast<long>(std::floor((s.x[k].y - lo) / h));
    ++per_slab[slab[k]];
    if (k > 0) {
      ASSERT_LE(slab[k - 1], slab[k]) << "rows not in slab order at row " << k;
    }
  }
  std::size_t bound = 0;
  for (const auto& [c, count] : per_slab)
    bound = std::max(bound, count + (per_slab.count(c + 1) ? per_slab.at(c + 1) : 0));
  const PairList& pl = w.pairs();
  ASSERT_GT(pl.size(), s.size() / 2);  // a loose packing (34 % solid): ~0.75 pairs per grain
  std::size_t widest = 0;
  for (std::size_t p = 0; p < pl.size(); ++p)
    widest =
        std::max<std::size_t>(widest, pl.j[p] > pl.i[p] ? pl.j[p] - pl.i[p] : pl.i[p] - pl.j[p]);
  std::cout << "[reorder] widest pair " << widest << " rows, bound " << bound << " of " << s.size()
            << "\n";
  EXPECT_LT(widest, bound);
}

// The same run with and without reordering: the same grains (by id) in the same places, up to
// the round-off of summing each grain's contact forces in another order, amplified by the
// collisions over 1500 steps (measured ~1e-18 m; 1e-9 m = 1e-7 of a radius is far below any
// physical difference and far above round-off).
TEST(DemReorder, SamePhysicsWithAndWithoutReordering) {
  WorldConfig off, on;
  off.reorder_interval = 0;
  on.reorder_interval = 50;
  on.reorder_min_grains = 0;
  World a(off), b(on);
  const double dt = test::make_net_scene(a, 400, 5);
  test::make_net_scene(b, 400, 5);
  test::run_exchanges(a, 60, 25, dt);
  test::run_exchanges(b, 60, 25, dt);
  EXPECT_GT(a.node_contact_count(), 0u);
  EXPECT_GT(a.grain_contact_count(), 10u);
  const auto xa = by_id(a, false), xb = by_id(b, false);
  double worst = 0;
  for (const auto& [id, x] : xa) worst = std::max(worst, norm(x - xb.at(id)));
  std::cout << "[reorder] largest position difference with/without reordering " << worst << " m\n";
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(a.node_contact_count(), b.node_contact_count());
  EXPECT_NE(mean_row_gap(a), mean_row_gap(b));  // b was reordered
}

// Checkpoint between reorders and exactly at a reorder step; restore in a fresh World and
// continue across several reorders: the bits of the straight run. Also on 2 threads.
TEST(DemReorder, RestartsAndThreadCountsStayBitIdentical) {
  WorldConfig cfg;
  cfg.reorder_interval = 40;
  cfg.skin_factor = 1.0;  // a long pair list, so the parallel paths run
  auto straight = [&](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    World w(cfg);
    const double dt = test::make_net_scene(w, 1500, 5);
    test::run_exchanges(w, 12, 25, dt);
    omp_set_num_threads(saved);
    return std::pair{save_checkpoint(w), w.node_forces()};
  };
  const auto one = straight(1);
  for (int stop : {3, 8}) {  // after 75 steps (between reorders) and 200 (a reorder step)
    World w(cfg);
    const double dt = test::make_net_scene(w, 1500, 5);
    test::run_exchanges(w, stop, 25, dt);
    const Checkpoint cp = save_checkpoint(w);
    World r(cfg);
    test::make_net_scene(r, 1500, 5);  // same scene (parameters, walls)
    restore_checkpoint(r, cp);
    test::run_exchanges(r, 12 - stop, 25, dt);
    EXPECT_TRUE(test::same_bits(save_checkpoint(r), one.first)) << "stop " << stop;
    EXPECT_TRUE(test::same_bits(r.node_forces(), one.second)) << "stop " << stop;
  }
  const auto two = straight(2);
  EXPECT_TRUE(test::same_bits(one.first, two.first));
  EXPECT_TRUE(test::same_bits(one.second, two.second));
}

}  // namespace
}  // namespace dfb::dem
