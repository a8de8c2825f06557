#include "lbm_solver/physics/grains.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dfb::lbm {
namespace {

// Per-slot passes over the grain cells run in parallel from this many slots on: below, a fork
// and join costs more than the pass (microseconds on a quiet machine, far more on a loaded one,
// where a thread waits for a core).
constexpr std::size_t kParallelSlots = std::size_t(1) << 17;

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Throws for the first grain (in list order) with a bad radius, a non-finite vector or an id seen
// before it. No allocation unless there is an error, apart from `ids` reaching its size.
void check_all(std::span<const GrainState> grains,
               std::vector<std::pair<std::int64_t, std::int32_t>>& ids) {
  ids.resize(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) ids[i] = {grains[i].id, std::int32_t(i)};
  std::sort(ids.begin(), ids.end());
  std::size_t dup_at = grains.size();  // the first grain whose id appeared earlier
  for (std::size_t k = 1; k < ids.size(); ++k)
    if (ids[k].first == ids[k - 1].first && (k < 2 || ids[k - 2].first != ids[k].first))
      dup_at = std::min(dup_at, std::size_t(ids[k].second));
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const GrainState& g = grains[i];
    const bool radius_ok = std::isfinite(g.radius) && g.radius > 0;
    const bool vectors_ok = finite(g.position) && finite(g.velocity) && finite(g.angular_velocity);
    if (radius_ok && vectors_ok && i != dup_at) continue;
    const std::string who = "grain id " + std::to_string(g.id);
    if (!radius_ok)
      throw std::invalid_argument(who + ": radius = " + std::to_string(g.radius) + " must be > 0");
    if (!vectors_ok)
      throw std::invalid_argument(who + ": position, velocity and angular velocity must be finite");
    throw std::invalid_argument(who + " appears twice");
  }
}

void slot_velocities(const Units& units, std::span<const GrainState> grains, GrainMap& map) {
  const std::size_t n = map.cell.size();
  map.velocity.resize(n);
#pragma omp parallel for schedule(static) if (n >= kParallelSlots)
  for (std::size_t s = 0; s < n; ++s) {
    const GrainState& g = grains[map.grain[s]];
    const Vec3& r = map.arm[s];
    const Vec3& w = g.angular_velocity;
    const Vec3 v{g.velocity.x + w.y * r.z - w.z * r.y, g.velocity.y + w.z * r.x - w.x * r.z,
                 g.velocity.z + w.x * r.y - w.y * r.x};
    map.velocity[s] = {units.velocity_to_lattice(v.x), units.velocity_to_lattice(v.y),
                       units.velocity_to_lattice(v.z)};
  }
}

}  // namespace

void map_grains(const Grid& grid, const std::vector<Cell>& flag, const Units& units,
                std::span<const GrainState> grains, GrainMap& map) {
  check_all(grains, map.ids);  // all checks before `map` changes
  if (map.slot_of_cell.size() != grid.cells()) {
    map.slot_of_cell.assign(grid.cells(), -1);
  } else {
    for (std::size_t c : map.cell) map.slot_of_cell[c] = -1;
  }
  map.cell.clear();
  map.grain.clear();
  map.arm.clear();
  map.best.clear();  // per slot: squared distance to its grain centre
  const double dx = grid.dx;
  // Grains in the order of the cells holding their centres (clamped into the grid): neighbouring
  // grains touch the same rows of slot_of_cell and flag, which then stay in cache (in list order
  // the bounding boxes jump through the grid: a cache miss per row). A cell belongs to the grain
  // with the smallest (squared distance, list index): the same owner in any visiting order.
  map.order.resize(grains.size());
  for (std::size_t gi = 0; gi < grains.size(); ++gi) {
    const Vec3& p = grains[gi].position;
    auto cell = [&](double c, double o, int n) {
      return std::size_t(std::clamp(std::floor((c - o) / dx), 0.0, double(n - 1)));
    };
    const std::size_t key =
        cell(p.x, grid.origin.x, grid.nx) +
        std::size_t(grid.nx) * (cell(p.y, grid.origin.y, grid.ny) +
                                std::size_t(grid.ny) * cell(p.z, grid.origin.z, grid.nz));
    map.order[gi] = {key, std::int32_t(gi)};
  }
  std::sort(map.order.begin(), map.order.end());
  for (const auto& [key, gi32] : map.order) {
    const std::int32_t gi = gi32;
    const GrainState& g = grains[gi];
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
    const double r2 = g.radius * g.radius;
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          // The distance first: most cells of the bounding box are outside the sphere, and the
          // flag and slot loads are the expensive part.
          const Vec3 c = grid.centre(x, y, z);
          const Vec3 r{c.x - g.position.x, c.y - g.position.y, c.z - g.position.z};
          const double d2 = r.x * r.x + r.y * r.y + r.z * r.z;
          if (d2 > r2) continue;
          const std::size_t idx = grid.index(x, y, z);
          if (flag[idx] == Cell::kWall || flag[idx] == Cell::kOutflow) continue;
          std::int32_t s = map.slot_of_cell[idx];
          if (s < 0) {
            s = std::int32_t(map.cell.size());
            map.slot_of_cell[idx] = s;
            map.cell.push_back(idx);
            map.grain.push_back(gi);
            map.arm.push_back(r);
            map.best.push_back(d2);
          } else if (d2 < map.best[s] || (d2 == map.best[s] && gi < map.grain[s])) {
            map.grain[s] = gi;
            map.arm[s] = r;
            map.best[s] = d2;
          }
        }
  }
  // Slots per grain (counting sort, slots increasing within a grain).
  map.first.assign(grains.size() + 1, 0);
  for (std::int32_t gi : map.grain) ++map.first[std::size_t(gi) + 1];
  for (std::size_t i = 0; i < grains.size(); ++i) map.first[i + 1] += map.first[i];
  map.slots.resize(map.cell.size());
  map.order.resize(grains.size());  // reused as the fill position per grain
  for (std::size_t i = 0; i < grains.size(); ++i) map.order[i].first = std::size_t(map.first[i]);
  for (std::size_t s = 0; s < map.cell.size(); ++s)
    map.slots[map.order[std::size_t(map.grain[s])].first++] = std::int32_t(s);
  slot_velocities(units, grains, map);
}

void update_grain_velocities(const Units& units, std::span<const GrainState> grains,
                             GrainMap& map) {
  check_all(grains, map.ids);
  slot_velocities(units, grains, map);
}

}  // namespace dfb::lbm
