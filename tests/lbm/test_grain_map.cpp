// The grain map (map_grains, rebuilt by Solver::set_grains for moving grains in a reused
// GrainMap) against a fresh one and against the definition cell by cell: a non-wall cell whose
// centre lies inside grains belongs to the nearest centre, ties to the earlier grain; the slots
// are in increasing cell index.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lbm_solver/physics/grains.hpp"

using namespace dfb::lbm;

namespace {

bool same3(const std::vector<Vec3>& u, const std::vector<Vec3>& v) {
  if (u.size() != v.size()) return false;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (u[i].x != v[i].x || u[i].y != v[i].y || u[i].z != v[i].z) return false;
  return true;
}

struct Rng {
  std::uint64_t s = 987654321;
  double operator()() {  // uniform in [0, 1)
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 53);
  }
};

// Owner of every cell by the definition, over all grains (-1: none).
std::vector<int> owners_by_definition(const Grid& g, const std::vector<Cell>& flag,
                                      const std::vector<GrainState>& grains) {
  std::vector<int> own(g.cells(), -1);
  std::vector<double> best(g.cells(), 0.0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        if (flag[i] == Cell::kWall || flag[i] == Cell::kOutflow) continue;
        const Vec3 c = g.centre(x, y, z);
        for (std::size_t k = 0; k < grains.size(); ++k) {
          const Vec3& p = grains[k].position;
          const Vec3 r{c.x - p.x, c.y - p.y, c.z - p.z};
          const double d2 = r.x * r.x + r.y * r.y + r.z * r.z;
          if (d2 > grains[k].radius * grains[k].radius) continue;
          if (own[i] < 0 || d2 < best[i]) {
            own[i] = int(k);
            best[i] = d2;
          }
        }
      }
  return own;
}

}  // namespace

// 300 rounds of random moves of 40 overlapping grains on a grid with wall and outflow cells:
// most grains drift by up to 0.02 dx, some move by up to 0.6 dx, jump anywhere (also far
// outside the grid and back), change radius, or sit exactly on another grain (every shared cell
// is a tie). After every round the map rebuilt in the reused GrainMap must equal a fresh one in
// every array, bit for bit (so the per-grain sums, which run over the slots in order, are the
// same bits: the reused scratch leaves nothing behind), and the owners must match the
// definition.
TEST(lbm_GrainMap, ReusedMapEqualsAFreshMapAndTheDefinitionOverRandomMoves) {
  Grid g;
  g.nx = 20;
  g.ny = 18;
  g.nz = 16;
  g.dx = 0.5;
  g.origin = {-1.0, 0.3, 0.0};
  std::vector<Cell> flag(g.cells(), Cell::kLiquid);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y) {
      flag[g.index(0, y, z)] = Cell::kWall;
      flag[g.index(g.nx - 1, y, z)] = Cell::kOutflow;
      for (int x = 8; x < 12; ++x)
        if (y > 10 && z < 5) flag[g.index(x, y, z)] = Cell::kWall;
    }
  for (std::size_t i = 0; i < g.cells(); i += 7)
    if (flag[i] == Cell::kLiquid) flag[i] = (i % 2) ? Cell::kGas : Cell::kInterface;
  const Units units(g.dx, 0.01, 1000.0);
  Rng rnd;
  const double lx = g.nx * g.dx, ly = g.ny * g.dx, lz = g.nz * g.dx;
  auto anywhere = [&]() {
    return Vec3{g.origin.x - 1.0 + (lx + 2.0) * rnd(), g.origin.y - 1.0 + (ly + 2.0) * rnd(),
                g.origin.z - 1.0 + (lz + 2.0) * rnd()};
  };
  std::vector<GrainState> grains(40);
  for (std::size_t i = 0; i < grains.size(); ++i)
    grains[i] = {std::int64_t(i), g.dx * (0.5 + 2.5 * rnd()), anywhere(), {}, {}};
  GrainMap inc;
  map_grains(g, flag, units, grains, inc);
  long ties = 0, covered = 0;
  for (int round = 0; round < 300; ++round) {
    for (std::size_t i = 0; i < grains.size(); ++i) {
      GrainState& s = grains[i];
      const double u = rnd();
      const double step = (u < 0.6 ? 0.02 : 0.6) * g.dx;
      if (u < 0.75) {
        s.position = {s.position.x + step * (2 * rnd() - 1), s.position.y + step * (2 * rnd() - 1),
                      s.position.z + step * (2 * rnd() - 1)};
      } else if (u < 0.8) {
        s.position = anywhere();
      } else if (u < 0.82) {
        s.position = {1e6 * (rnd() - 0.5), -3.0, 2.0};  // far outside: covers no cell
      } else if (u < 0.87) {
        s.radius = g.dx * (0.5 + 2.5 * rnd());
      } else if (u < 0.9 && i > 0) {
        s.position = grains[i - 1].position;  // exact ties with the previous grain
        s.radius = grains[i - 1].radius;
        ++ties;
      }
      s.velocity = {rnd() - 0.5, rnd() - 0.5, rnd() - 0.5};
      s.angular_velocity = {rnd() - 0.5, rnd() - 0.5, rnd() - 0.5};
    }
    map_grains(g, flag, units, grains, inc);
    covered += long(inc.cell.size());
    GrainMap fresh;
    map_grains(g, flag, units, grains, fresh);
    ASSERT_EQ(inc.slot_of_cell, fresh.slot_of_cell) << "round " << round;
    ASSERT_EQ(inc.cell, fresh.cell) << "round " << round;
    ASSERT_EQ(inc.grain, fresh.grain) << "round " << round;
    ASSERT_TRUE(same3(inc.arm, fresh.arm)) << "round " << round;
    ASSERT_TRUE(same3(inc.velocity, fresh.velocity)) << "round " << round;
    const std::vector<int> own = owners_by_definition(g, flag, grains);
    for (std::size_t c = 0; c < g.cells(); ++c) {
      const int s = fresh.slot_of_cell[c];
      ASSERT_EQ(s < 0 ? -1 : fresh.grain[std::size_t(s)], own[c]) << "cell " << c;
    }
    for (std::size_t k = 1; k < fresh.cell.size(); ++k)  // canonical layout
      ASSERT_LT(fresh.cell[k - 1], fresh.cell[k]);
  }
  // Ties happened many times, and the grains covered cells (~a thousand per round).
  EXPECT_GT(ties, 50);
  EXPECT_GT(covered, 300L * 100);
}
