// The in-place general sweep (SweepMode::kPush then kLocal, sweep_general.hpp) against the
// two-array sweep (Solver::allow_in_place(false)): the in-place solver takes every step in place,
// an AA pair possibly spanning two advance() calls (the pushed layout kept between them, state()
// bringing it back), so advance(n), n calls of advance(1) and n two-array steps must leave the
// same State bit for bit (distributions of every cell including the zeros of gas and wall cells,
// mass, fill, flags, outflow, clamp counts) and the same grain loads. Exact equality is the right
// tolerance: all orders evaluate the same arithmetic on the same values, only where the values
// are stored differs.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <span>

#include "scenes.hpp"

namespace dfb::lbm::test {
namespace {

struct Outcome {
  State state;
  std::vector<GrainLoad> loads;
  std::vector<Diagnostics> series;  // inspect() after every call (one step per call)
};

// How the steps are taken: in place in one advance() call, in place one step per call (every
// call ends half-way through a pair or after it), or between two arrays one step per call.
enum class Way { kOneCall, kStepByStep, kTwoArrays };

Outcome run(const State& init, const ModelSpec& spec, std::span<const GrainState> grains, int steps,
            Way way) {
  Solver s(init, spec);
  if (!grains.empty()) s.set_grains(grains);
  EXPECT_TRUE(s.in_place());
  s.allow_in_place(way != Way::kTwoArrays);
  if (way == Way::kOneCall) {
    s.advance(steps);
    return {s.state(), s.window_loads(), {}};
  }
  std::vector<Diagnostics> series;
  for (int k = 0; k < steps; ++k) {
    s.advance(1);
    // Half the time in the pushed layout; with the fluid upstream of the middle of x.
    series.push_back(s.inspect({}, init.grid.nx / 2).diagnostics);
  }
  return {s.state(), s.window_loads(), series};
}

bool same_diagnostics(const Diagnostics& a, const Diagnostics& b) {
  auto eq = [](double u, double v) { return std::memcmp(&u, &v, sizeof(double)) == 0; };
  return a.step == b.step && eq(a.fluid_mass, b.fluid_mass) && eq(a.momentum.x, b.momentum.x) &&
         eq(a.momentum.y, b.momentum.y) && eq(a.momentum.z, b.momentum.z) &&
         eq(a.kinetic_energy, b.kinetic_energy) && eq(a.max_lattice_speed, b.max_lattice_speed) &&
         eq(a.outflow_mass, b.outflow_mass) && a.clamp_low == b.clamp_low &&
         a.clamp_high == b.clamp_high && a.liquid_cells == b.liquid_cells &&
         a.interface_cells == b.interface_cells && eq(a.mass_upstream, b.mass_upstream);
}

void expect_same(const Outcome& a, const Outcome& b) {
  EXPECT_TRUE(same_bits(a.state.f, b.state.f));
  EXPECT_TRUE(same_bits(a.state.mass, b.state.mass));
  EXPECT_TRUE(same_bits(a.state.fill, b.state.fill));
  EXPECT_TRUE(same_bits(a.state.flag, b.state.flag));
  EXPECT_TRUE(same_state(a.state, b.state));
  ASSERT_EQ(a.loads.size(), b.loads.size());
  if (!a.loads.empty()) {
    EXPECT_EQ(std::memcmp(a.loads.data(), b.loads.data(), a.loads.size() * sizeof(GrainLoad)), 0);
  }
}

// Both in-place ways against the two-array steps.
Outcome expect_in_place_same(const State& init, const ModelSpec& spec,
                             std::span<const GrainState> grains, int steps) {
  const Outcome ref = run(init, spec, grains, steps, Way::kTwoArrays);
  {
    SCOPED_TRACE("one advance() call");
    expect_same(run(init, spec, grains, steps, Way::kOneCall), ref);
  }
  {
    SCOPED_TRACE("one step per advance() call");
    const Outcome o = run(init, spec, grains, steps, Way::kStepByStep);
    expect_same(o, ref);
    EXPECT_EQ(o.series.size(), ref.series.size());
    for (std::size_t k = 0; k < std::min(o.series.size(), ref.series.size()); ++k)
      EXPECT_TRUE(same_diagnostics(o.series[k], ref.series[k])) << "after step " << k + 1;
  }
  return ref;
}

// Cells of each kind in a state (to show a scene exercises what it is meant to).
int count(const State& s, Cell c) {
  return int(std::count(s.flag.begin(), s.flag.end(), c));
}

// A free-surface Bingham dam break with TRT and two moving grains, closed in x and z (the
// closed x face with the row ends outside a vector: nx = 41), on one and on two threads (the
// grid is above kParallelMin). The collapse converts cells both ways and makes droplets.
TEST(lbm_InPlace, DamBreakWithGrainsEqualsTwoArraySteps) {
  ModelSpec spec = lattice_spec(0.6, {0, 0, -2e-4});
  spec.collision = Collision::kTrt;
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = 1e-4;
  spec.tau_max = 1.5;  // low, so that the clamp acts (its counts are compared too)
  const LatticeModel m = make_lattice_model(spec);
  const State init = dam_break_state(m, 41, 16, 32, 13, 22);
  ASSERT_GE(init.grid.cells(), kParallelMin);
  const GrainState grains[2] = {{1, 2.5, {6, 8, 6}, {0.01, 0, 0}, {}},
                                {2, 2.0, {8, 5, 12}, {0, 0, -0.01}, {0.01, 0, 0}}};
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    const Outcome a = expect_in_place_same(init, spec, grains, 60);
    // Guards that the scene exercises what it is for, not tolerances: measured 566 interface
    // cells and 30 594 clamps; a few would already reach the snapshot and clamp paths.
    EXPECT_GT(count(a.state, Cell::kInterface), 100);
    EXPECT_GT(a.state.clamp_high + a.state.clamp_low, 0u);
  }
  omp_set_num_threads(2);
}

// Liquid running down a tilted closed channel into outflow cells at its end (the zero-gradient
// values are among the snapshot's), with a free surface, BGK, Newtonian.
TEST(lbm_InPlace, FreeSurfaceOutflowEqualsTwoArraySteps) {
  const ModelSpec spec = lattice_spec(0.55, {3e-4, 0, -3e-4});
  const LatticeModel m = make_lattice_model(spec);
  State init(make_grid(37, 7, 12, false, true, false));
  mark_outflow(init, box_region({35, -1, -1}, {38, 8, 13}));
  fill_region(init, box_region({18, -1, 0}, {35, 8, 8}));
  finalize_fluid(init, m, true);
  const Outcome a = expect_in_place_same(init, spec, {}, 80);
  EXPECT_GT(a.state.outflow_mass, 1.0);  // the outflow branch ran (measured 44.8)
}

// No free surface: a periodic-x duct with an obstacle and a moving lid, Herschel-Bulkley
// (every cell takes the one-by-one scalar collision) and Bingham with TRT (the vector path),
// with a grain, run for an odd number of steps (the last one leaves the pushed layout).
TEST(lbm_InPlace, WallsMovingLidAndRheologiesEqualTwoArraySteps) {
  for (RheologyKind kind : {RheologyKind::kHerschelBulkley, RheologyKind::kBingham}) {
    ModelSpec spec = lattice_spec(0.6, {2e-5, 0, -1e-5});
    spec.collision = Collision::kTrt;
    spec.fluid.rheology = kind;
    spec.fluid.yield_stress = 2e-5;
    spec.fluid.consistency = 0.05;
    spec.fluid.flow_index = 0.7;
    spec.tau_max = 3.0;
    spec.grain_tau = 1.0;
    const LatticeModel m = make_lattice_model(spec);
    State init(make_grid(21, 8, 9, true, false, false));
    mark_walls(init, cylinder_region({0, 4, 4.5}, {1, 0, 0}, 2.0));
    mark_walls(init, box_region({-1, -1, 8}, {22, 9, 10}), {0.05, 0.0, 0.0});
    fill_region(init, [](const Vec3&) { return true; });
    finalize_fluid(init, m, false);
    perturb(init);
    const GrainState grain{7, 1.6, {5.0, 6.0, 2.5}, {0.01, 0, 0}, {0, 0.005, 0}};
    const int ns = 13;
    expect_in_place_same(init, spec, std::span(&grain, 1), ns);
  }
}

// Small grids, where rows are shorter than a vector, periodic axes wrap onto a cell's own
// neighbours and every cell is near a face: dam breaks on every combination of periodic and
// closed x and y.
TEST(lbm_InPlace, SmallGridsEqualTwoArraySteps) {
  const ModelSpec spec = lattice_spec(0.7, {1e-4, 0, -3e-4});
  const LatticeModel m = make_lattice_model(spec);
  for (int nx : {1, 2, 3, 9, 17})
    for (int per = 0; per < 4; ++per) {
      State init(make_grid(nx, 3 + nx % 3, 10, per & 1, per & 2, false));
      fill_region(init, box_region({-1, -1, 0}, {0.6 * nx + 0.5, 9, 6}));
      finalize_fluid(init, m, true);
      perturb(init);
      SCOPED_TRACE(testing::Message() << "nx " << nx << " periodic " << per);
      expect_in_place_same(init, spec, {}, 30);
    }
}

// Grids one or two cells across in y or z, periodic or closed, and a periodic z: the pushed
// layout's neighbour of a cell may be the cell itself (one cell across, periodic) or the same
// neighbour on both sides (two cells). Liquid in x < 3 runs along x under gravity.
TEST(lbm_InPlace, ThinYAndZGridsEqualTwoArraySteps) {
  const ModelSpec spec = lattice_spec(0.7, {2e-4, 0, 0});
  const LatticeModel m = make_lattice_model(spec);
  const int sizes[][2] = {{1, 6}, {2, 6}, {4, 1}, {4, 2}, {3, 3}};
  for (const auto& yz : sizes)
    for (int per = 0; per < 4; ++per) {
      const int ny = yz[0], nz = yz[1];
      State init(make_grid(9, ny, nz, false, per & 1, per & 2));
      fill_region(init, box_region({-1, -1, -1}, {3, double(ny) + 1, double(nz) + 1}));
      finalize_fluid(init, m, true);
      perturb(init);
      SCOPED_TRACE(testing::Message() << "ny " << ny << " nz " << nz << " periodic y/z " << per);
      ASSERT_GT(count(init, Cell::kInterface), 0);
      expect_in_place_same(init, spec, {}, 21);
    }
}

// A droplet in the air (eight interface cells, no other interface cell within two cells) is
// brought to rest by convert_cells at every step: its distributions change between the sweeps,
// so the in-place solver may not reuse the values it kept from the sweep for its snapshot.
TEST(lbm_InPlace, DropletBroughtToRestEqualsTwoArraySteps) {
  const ModelSpec spec = lattice_spec(0.6, {0, 0, -2e-4});
  const LatticeModel m = make_lattice_model(spec);
  State init(make_grid(20, 12, 20, false, false, false));
  fill_region(init, box_region({-1, -1, 0}, {21, 13, 5}));
  fill_region(init, box_region({9, 5, 14}, {11, 7, 16}));
  finalize_fluid(init, m, true);
  perturb(init);
  const std::size_t drop = init.grid.index(9, 5, 14);
  ASSERT_EQ(init.flag[drop], Cell::kInterface);
  const Outcome a = expect_in_place_same(init, spec, {}, 40);
  EXPECT_EQ(a.state.flag[drop], Cell::kInterface);  // still there, held at rest
}

// Every fluid cell's distributions as the solver reads them in its current layout (the per-window
// readers' path) against the usual layout of `ref`.
bool same_distributions(const Solver& s, const State& ref) {
  const Grid& g = ref.grid;
  double f[kQ];
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        if (ref.flag[i] != Cell::kLiquid && ref.flag[i] != Cell::kInterface) continue;
        s.distributions(x, y, z, f);
        for (int q = 0; q < kQ; ++q)
          if (std::memcmp(&f[q], &ref.f[q * g.stride() + i], sizeof(double)) != 0) return false;
      }
  return true;
}

// The debris-flow case: a free surface in a half-pipe channel (wall cells along the fluid,
// new interface and gas cells next to walls) running into outflow cells, with a moving grain,
// above kParallelMin, on one and two threads. The in-place run is cut into advance() calls of
// 2, 1, 3, 2, ... steps (so pairs span calls), gets new grains between calls (also half-way
// through a pair), is read between calls as a driver reads it (inspect(), distributions(),
// density(), window loads: in whatever layout it is), has its state taken half-way through a
// pair once, is restored from its own state once and takes one call between two arrays; the
// other run takes every step between two arrays with the same grains at the same steps.
TEST(lbm_InPlace, ChannelWithWallsOutflowGrainsAndCallSplitsEqualsTwoArraySteps) {
  ModelSpec spec = lattice_spec(0.58, {3e-4, 0, -4e-4});
  spec.collision = Collision::kTrt;
  spec.fluid.rheology = RheologyKind::kBingham;
  spec.fluid.yield_stress = 2e-5;
  const LatticeModel m = make_lattice_model(spec);
  State init(make_grid(60, 16, 20, false, false, false));
  mark_half_pipe(init, 8.0, 8.0, 7.0);
  mark_outflow(init, box_region({58, -1, -1}, {61, 17, 21}));
  fill_region(init, box_region({25, -1, -1}, {58, 17, 12}));  // up to the outflow cells
  finalize_fluid(init, m, true);
  ASSERT_GE(init.grid.cells(), kParallelMin);
  ASSERT_GT(count(init, Cell::kWall), 1000);
  const int splits[] = {2, 1, 3, 2, 2, 1, 4, 2, 3, 2, 2, 1, 2, 4, 2, 2, 3, 2, 2, 2, 1, 1, 1};
  auto grain_at = [](int k) {
    return GrainState{3, 1.8, {6.0 + 0.05 * k, 8.0, 3.5}, {0.05, 0, 0}, {0, 0.01, 0}};
  };
  const std::size_t probe = init.grid.index(40, 8, 6);  // a liquid cell
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    Solver a(init, spec), b(init, spec);
    ASSERT_TRUE(a.in_place());
    b.allow_in_place(false);
    int k = 0, half_way = 0;
    bool pushed = false;
    for (int n : splits) {
      SCOPED_TRACE(testing::Message() << "threads " << t << " step " << k);
      const GrainState g = grain_at(k);
      a.set_grains(std::span(&g, 1));
      b.set_grains(std::span(&g, 1));
      // pushed: a's pair is half done (an odd number of in-place steps since the layout was
      // last brought back by state(), restore() or a two-array call).
      if (k == 11) {
        EXPECT_TRUE(pushed);
        EXPECT_TRUE(same_state(a.state(), b.state()));  // brought back half-way
        pushed = false;
      }
      if (k == 20) {
        a.restore(State(a.state()));
        pushed = false;
      }
      a.allow_in_place(k != 15);
      a.advance(n);
      pushed = k != 15 && (pushed != (n % 2 == 1));
      for (int i = 0; i < n; ++i) b.advance(1);
      k += n;
      half_way += pushed;
      const Inspection ia = a.inspect(), ib = b.inspect();
      EXPECT_TRUE(same_diagnostics(ia.diagnostics, ib.diagnostics));
      EXPECT_EQ(ia.divergence.has_value(), ib.divergence.has_value());
      EXPECT_TRUE(same_diagnostics(a.diagnostics(), b.diagnostics()));
      EXPECT_EQ(a.check().has_value(), b.check().has_value());
      EXPECT_TRUE(same_distributions(a, b.state()));
      const double da = a.density(probe), db = b.density(probe);
      EXPECT_EQ(std::memcmp(&da, &db, sizeof(double)), 0);
      const std::vector<GrainLoad> la = a.window_loads(), lb = b.window_loads();
      EXPECT_EQ(std::memcmp(la.data(), lb.data(), la.size() * sizeof(GrainLoad)), 0);
    }
    EXPECT_GT(half_way, 5);  // the readers met the pushed layout (not a tolerance)
    expect_same({a.state(), a.window_loads(), {}}, {b.state(), b.window_loads(), {}});
    // Guards as above (measured: outflow 37.8, 596 interface cells, 4292 wall cells).
    EXPECT_GT(a.state().outflow_mass, 0.5);
    EXPECT_GT(count(a.state(), Cell::kInterface), 100);
  }
  omp_set_num_threads(2);
}

// A liquid cell next to a gas cell (a state convert_cells never leaves) keeps the two-array
// sweep: in place, its own values would be read after a neighbour overwrote them.
TEST(lbm_InPlace, LiquidTouchingGasKeepsTheTwoArraySweep) {
  const ModelSpec spec = lattice_spec(0.7);
  const LatticeModel m = make_lattice_model(spec);
  State s(make_grid(8, 8, 8, false, false, false));
  fill_region(s, box_region({0, 0, 0}, {8, 8, 4}));
  finalize_fluid(s, m, false);
  EXPECT_TRUE(Solver(s, spec).in_place());
  for (std::size_t i = 0; i < s.flag.size(); ++i)
    if (s.flag[i] == Cell::kInterface) s.flag[i] = Cell::kLiquid;
  EXPECT_FALSE(Solver(s, spec).in_place());
}

}  // namespace
}  // namespace dfb::lbm::test
