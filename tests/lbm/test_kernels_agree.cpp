// The optimized kernels against the plain reference twin (reference.cpp), and against each
// other. Tolerance 1e-13: the kernels evaluate the same formulas in a different order, so they
// agree to a few ulps per step on O(1) distributions.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lbm_solver/physics/bulk_mask.hpp"
#include "lbm_solver/physics/reference.hpp"
#include "lbm_solver/physics/sweep_box.hpp"
#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

namespace {

void run_general(State& s, const LatticeModel& m, const SweepFeatures& ft, int steps,
                 const GrainMap* map = nullptr) {
  std::vector<double> other(s.f.size(), 0.0), rho(s.grid.cells());
  std::vector<Vec3> force(map ? map->cell.size() : 0);
  for (int k = 0; k < steps; ++k) {
    SweepInput in;
    in.grid = &s.grid;
    in.model = &m;
    in.fin = s.f.data();
    in.fout = other.data();
    in.flag = s.flag.data();
    in.wall_tag = s.wall_tag.data();
    in.wall_velocity = s.wall_velocity.data();
    in.mass = s.mass.data();
    in.fill = s.fill.data();
    in.rho_out = rho.data();
    if (map) {
      in.grain_slot = map->slot_of_cell.data();
      in.slot_velocity = map->velocity.data();
      in.slot_force = force.data();
    }
    sweep_general(in, ft);
    s.f.swap(other);
  }
}

}  // namespace

TEST(lbm_KernelsAgree, PlainBoxMatchesReferenceBgkAndTrt) {
  for (Collision c : {Collision::kBgk, Collision::kTrt}) {
    ModelSpec spec = lattice_spec(0.7, {1e-5, -2e-5, 3e-5});
    spec.collision = c;
    const LatticeModel m = make_lattice_model(spec);
    State a = full_state(make_grid(12, 7, 5, true, true, true), m);
    perturb(a);
    State b = a;
    std::vector<double> other(a.f.size());
    for (int k = 0; k < 15; ++k) {
      sweep_box(a.grid, m, a.f.data(), other.data());
      a.f.swap(other);
      reference_step(b, m);
    }
    EXPECT_LT(max_diff(a.f, b.f), 1e-13);
  }
}

TEST(lbm_KernelsAgree, GeneralMatchesPlainBoxOnPeriodicBox) {
  const LatticeModel m = make_lattice_model(lattice_spec(0.9, {0, 1e-5, 0}));
  State a = full_state(make_grid(9, 6, 4, true, true, true), m);
  perturb(a);
  State b = a;
  std::vector<double> other(a.f.size());
  for (int k = 0; k < 10; ++k) {
    sweep_box(a.grid, m, a.f.data(), other.data());
    a.f.swap(other);
  }
  run_general(b, m, {}, 10);
  EXPECT_LT(max_diff(a.f, b.f), 1e-13);
}

TEST(lbm_KernelsAgree, GeneralMatchesReferenceWithWallsMovingLidBinghamTrtAndGrain) {
  ModelSpec spec = lattice_spec(0.6, {2e-5, 0, -1e-5});
  spec.collision = Collision::kTrt;
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = 2e-5;
  spec.tau_max = 3.0;
  spec.grain_tau = 1.0;
  const LatticeModel m = make_lattice_model(spec);
  State a(make_grid(10, 8, 9, true, false, false));
  mark_walls(a, cylinder_region({0, 4, 4.5}, {1, 0, 0}, 2.0));            // an obstacle
  mark_walls(a, box_region({-1, -1, 8}, {11, 9, 10}), {0.05, 0.0, 0.0});  // moving lid
  fill_region(a, [](const Vec3&) { return true; });
  finalize_fluid(a, m, false);
  perturb(a);
  const Units un(1, 1, 1);
  const GrainState grain{7, 1.6, {5.0, 6.0, 2.5}, {0.01, 0, 0}, {0, 0.005, 0}};
  const GrainMap map = map_grains(a.grid, a.flag, un, std::span(&grain, 1));
  ASSERT_GT(map.cell.size(), 5u);
  State b = a;
  run_general(a, m, {false, true, true}, 12, &map);
  for (int k = 0; k < 12; ++k) reference_step(b, m, &map);
  EXPECT_LT(max_diff(a.f, b.f), 1e-13);
}

TEST(lbm_Determinism, BitIdenticalForOneAndTwoThreads) {
  ModelSpec spec = lattice_spec(0.6, {0, 0, -2e-4});
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = 1e-5;
  const LatticeModel m = make_lattice_model(spec);
  // Grids above kParallelMin cells, so that two threads really share the work.
  const State init = dam_break_state(m, 40, 16, 32, 12, 20);
  const GrainState grains[2] = {{1, 2.5, {6, 8, 6}, {0.01, 0, 0}, {}},
                                {2, 2.0, {8, 5, 12}, {0, 0, -0.01}, {0.01, 0, 0}}};
  ASSERT_GE(init.grid.cells(), kParallelMin);
  State out[2];
  std::vector<GrainLoad> loads[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    Solver s(init, spec);
    s.set_grains(grains);
    s.advance(60);
    out[t] = s.state();
    loads[t] = s.window_loads();
  }
  omp_set_num_threads(2);
  EXPECT_TRUE(same_state(out[0], out[1]));
  EXPECT_EQ(std::memcmp(loads[0].data(), loads[1].data(), 2 * sizeof(GrainLoad)), 0);
  // And the plain box kernel.
  const LatticeModel mb = make_lattice_model(lattice_spec(0.7, {1e-5, 0, 0}));
  State box[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    Solver s(full_state(make_grid(32, 32, 16, true, true, true), mb),
             lattice_spec(0.7, {1e-5, 0, 0}));
    EXPECT_EQ(s.kernel(), Kernel::kPlainBox);
    s.advance(10);
    box[t] = s.state();
  }
  omp_set_num_threads(2);
  EXPECT_TRUE(same_state(box[0], box[1]));
}

// Grain cells away from walls take the vectorized bulk path: compare it with the reference too,
// with the per-slot forces.
TEST(lbm_KernelsAgree, BulkGrainCellsMatchReference) {
  ModelSpec spec = lattice_spec(0.7, {0, 0, -1e-5});
  spec.collision = Collision::kTrt;
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = 1e-5;
  const LatticeModel m = make_lattice_model(spec);
  State a = full_state(make_grid(14, 12, 12, true, true, true), m);
  perturb(a);
  const GrainState grains[2] = {{1, 2.5, {6, 6, 6}, {0.01, -0.005, 0}, {0, 0, 0.004}},
                                {2, 1.8, {10.5, 5, 7}, {0, 0.01, 0}, {0.003, 0, 0}}};
  const GrainMap map = map_grains(a.grid, a.flag, Units(1, 1, 1), grains);
  State b = a;
  std::vector<Vec3> fa(map.cell.size()), fb(map.cell.size());
  std::vector<double> other(a.f.size(), 0.0), rho(a.grid.cells());
  for (int k = 0; k < 8; ++k) {
    SweepInput in;
    in.grid = &a.grid;
    in.model = &m;
    in.fin = a.f.data();
    in.fout = other.data();
    in.flag = a.flag.data();
    in.wall_tag = a.wall_tag.data();
    in.wall_velocity = a.wall_velocity.data();
    in.mass = a.mass.data();
    in.fill = a.fill.data();
    in.rho_out = rho.data();
    in.grain_slot = map.slot_of_cell.data();
    in.slot_velocity = map.velocity.data();
    in.slot_force = fa.data();
    sweep_general(in, {false, true, true});
    a.f.swap(other);
    reference_step(b, m, &map, &fb);
  }
  EXPECT_LT(max_diff(a.f, b.f), 1e-13);
  double df = 0;
  for (std::size_t k = 0; k < fa.size(); ++k)
    df = std::max({df, std::abs(fa[k].x - fb[k].x), std::abs(fa[k].y - fb[k].y),
                   std::abs(fa[k].z - fb[k].z)});
  EXPECT_LT(df, 1e-14);
}

// The word-wise bulk mask of the general sweep against the rule cell by cell, on random rows of
// all five flag values (mostly liquid, so that bulk cells occur), for every row length and
// range from 1 to 70 cells: the short ranges take the per-cell tail, the others whole words and
// an overlapping last word. Exact: the mask is a classification. Bytes outside the range must
// stay untouched.
TEST(lbm_KernelsAgree, BulkMaskWordsEqualPerCellRule) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> pick(0, 99);
  auto flag = [&] {
    const int r = pick(rng);  // 94 % liquid, 3 % interface, 1 % each of wall, outflow, gas
    return r < 94 ? Cell::kLiquid : r < 96 ? Cell::kInterface : Cell(r - 96 == 3 ? 0 : r - 96 + 2);
  };
  int bulk = 0, other = 0;
  for (int n = 2; n <= 72; ++n) {
    for (int rep = 0; rep < 20; ++rep) {
      std::vector<Cell> rows[9];
      for (auto& r : rows) {
        r.resize(std::size_t(n));
        for (Cell& c : r) c = flag();
      }
      const Cell* frow[kQ];
      for (int q = 0; q < kQ; ++q) frow[q] = rows[(kC[q][1] + 1) + 3 * (kC[q][2] + 1)].data();
      const int v0 = 1 + pick(rng) % std::max(1, n / 4), v1 = std::max(v0, n - 1 - pick(rng) % 3);
      std::vector<std::uint8_t> bm(std::size_t(n) + 1, 0xAA);
      bulk_mask(frow[0], frow, v0, v1, bm.data());
      for (int x = 0; x <= n; ++x) {
        if (x < v0 || x >= v1) {
          ASSERT_EQ(bm[x], 0xAA) << "n " << n << " x " << x;
          continue;
        }
        bool ok = frow[0][x] == Cell::kLiquid;
        for (int q = 1; q < kQ; ++q) {
          const Cell c = frow[q][x - kC[q][0]];
          ok = ok && (c == Cell::kLiquid || c == Cell::kInterface);
        }
        ASSERT_EQ(bm[x], ok ? 1 : 0) << "n " << n << " x " << x << " range " << v0 << " " << v1;
        (ok ? bulk : other) += 1;
      }
    }
  }
  EXPECT_GT(bulk, 1000);  // both outcomes exercised
  EXPECT_GT(other, 1000);
}
