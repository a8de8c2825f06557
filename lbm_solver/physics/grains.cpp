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

GrainMap map_grains(const Grid& grid, const std::vector<Cell>& flag, const Units& units,
                    std::span<const GrainState> grains) {
  GrainMap map;
  map.slot_of_cell.assign(grid.cells(), -1);
  std::set<std::int64_t> ids;
  std::vector<double> best(grid.cells(), 0.0);
  std::vector<std::int32_t> owner(grid.cells(), -1);
  for (std::size_t gi = 0; gi < grains.size(); ++gi) {
    const GrainState& g = grains[gi];
    check(g, ids);
    const double dx = grid.dx;
    auto lo = [&](double c, double o) { return int(std::floor((c - g.radius - o) / dx - 0.5)); };
    auto hi = [&](double c, double o) { return int(std::ceil((c + g.radius - o) / dx - 0.5)); };
    const int x0 = std::max(0, lo(g.position.x, grid.origin.x));
    const int x1 = std::min(grid.nx - 1, hi(g.position.x, grid.origin.x));
    const int y0 = std::max(0, lo(g.position.y, grid.origin.y));
    const int y1 = std::min(grid.ny - 1, hi(g.position.y, grid.origin.y));
    const int z0 = std::max(0, lo(g.position.z, grid.origin.z));
    const int z1 = std::min(grid.nz - 1, hi(g.position.z, grid.origin.z));
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const std::size_t idx = grid.index(x, y, z);
          if (flag[idx] == Cell::kWall || flag[idx] == Cell::kOutflow) continue;
          const Vec3 c = grid.centre(x, y, z);
          const double d2 = (c.x - g.position.x) * (c.x - g.position.x) +
                            (c.y - g.position.y) * (c.y - g.position.y) +
                            (c.z - g.position.z) * (c.z - g.position.z);
          if (d2 > g.radius * g.radius) continue;
          if (owner[idx] < 0 || d2 < best[idx]) {
            owner[idx] = std::int32_t(gi);
            best[idx] = d2;
          }
        }
  }
  for (std::size_t idx = 0; idx < grid.cells(); ++idx) {
    if (owner[idx] < 0) continue;
    const GrainState& g = grains[owner[idx]];
    const int x = int(idx % grid.nx), y = int((idx / grid.nx) % grid.ny),
              z = int(idx / (std::size_t(grid.nx) * grid.ny));
    const Vec3 c = grid.centre(x, y, z);
    const Vec3 r{c.x - g.position.x, c.y - g.position.y, c.z - g.position.z};
    const Vec3& w = g.angular_velocity;
    const Vec3 v{g.velocity.x + w.y * r.z - w.z * r.y, g.velocity.y + w.z * r.x - w.x * r.z,
                 g.velocity.z + w.x * r.y - w.y * r.x};
    map.slot_of_cell[idx] = std::int32_t(map.cell.size());
    map.cell.push_back(idx);
    map.grain.push_back(owner[idx]);
    map.arm.push_back(r);
    map.velocity.push_back({units.velocity_to_lattice(v.x), units.velocity_to_lattice(v.y),
                            units.velocity_to_lattice(v.z)});
  }
  return map;
}

}  // namespace dfb::lbm
