#include "lbm_solver/physics/grains.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace dfb::lbm {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check(const GrainState& g, std::set<std::int64_t>& ids) {
  const std::string who = "grain id " + std::to_string(g.id);
  if (!(std::isfinite(g.radius) && g.radius > 0))
    throw std::invalid_argument(who + ": radius = " + std::to_string(g.radius) + " must be > 0");
  if (!finite(g.position) || !finite(g.velocity) || !finite(g.angular_velocity))
    throw std::invalid_argument(who + ": position, velocity and angular velocity must be finite");
  if (!ids.insert(g.id).second) throw std::invalid_argument(who + " appears twice");
}

}  // namespace

void map_grains(const Grid& grid, const std::vector<Cell>& flag, const Units& units,
                std::span<const GrainState> grains, GrainMap& map) {
  std::set<std::int64_t> ids;
  for (const GrainState& g : grains) check(g, ids);  // all checks before `map` changes
  if (map.slot_of_cell.size() != grid.cells()) {
    map.slot_of_cell.assign(grid.cells(), -1);
  } else {
    for (std::size_t c : map.cell) map.slot_of_cell[c] = -1;
  }
  map.cell.clear();
  map.grain.clear();
  map.arm.clear();
  map.velocity.clear();
  std::vector<double> best;  // per slot: squared distance to its grain centre
  for (std::size_t gi = 0; gi < grains.size(); ++gi) {
    const GrainState& g = grains[gi];
    const double dx = grid.dx;
    // Cell range of the bounding box, clamped in floating point before the cast (a grain far
    // outside the grid must not overflow an int).
    auto lo = [&](double c, double o, int n) {
      return int(std::clamp(std::floor((c - g.radius - o) / dx - 0.5), 0.0, double(n)));
    };
    auto hi = [&](double c, double o, int n) {
      return int(std::clamp(std::ceil((c + g.radius - o) / dx - 0.5), -1.0, double(n - 1)));
    };
    const int x0 = lo(g.position.x, grid.origin.x, grid.nx);
    const int x1 = hi(g.position.x, grid.origin.x, grid.nx);
    const int y0 = lo(g.position.y, grid.origin.y, grid.ny);
    const int y1 = hi(g.position.y, grid.origin.y, grid.ny);
    const int z0 = lo(g.position.z, grid.origin.z, grid.nz);
    const int z1 = hi(g.position.z, grid.origin.z, grid.nz);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const std::size_t idx = grid.index(x, y, z);
          if (flag[idx] == Cell::kWall || flag[idx] == Cell::kOutflow) continue;
          const Vec3 c = grid.centre(x, y, z);
          const Vec3 r{c.x - g.position.x, c.y - g.position.y, c.z - g.position.z};
          const double d2 = r.x * r.x + r.y * r.y + r.z * r.z;
          if (d2 > g.radius * g.radius) continue;
          std::int32_t s = map.slot_of_cell[idx];
          if (s < 0) {
            s = std::int32_t(map.cell.size());
            map.slot_of_cell[idx] = s;
            map.cell.push_back(idx);
            map.grain.push_back(std::int32_t(gi));
            map.arm.push_back(r);
            best.push_back(d2);
          } else if (d2 < best[s]) {
            map.grain[s] = std::int32_t(gi);
            map.arm[s] = r;
            best[s] = d2;
          }
        }
  }
  map.velocity.resize(map.cell.size());
  for (std::size_t s = 0; s < map.cell.size(); ++s) {
    const GrainState& g = grains[map.grain[s]];
    const Vec3& r = map.arm[s];
    const Vec3& w = g.angular_velocity;
    const Vec3 v{g.velocity.x + w.y * r.z - w.z * r.y, g.velocity.y + w.z * r.x - w.x * r.z,
                 g.velocity.z + w.x * r.y - w.y * r.x};
    map.velocity[s] = {units.velocity_to_lattice(v.x), units.velocity_to_lattice(v.y),
                       units.velocity_to_lattice(v.z)};
  }
}

}  // namespace dfb::lbm
