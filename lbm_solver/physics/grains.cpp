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

Vec3 rigid_velocity(const Units& units, const GrainState& g, const Vec3& r) {
  const Vec3& w = g.angular_velocity;
  const Vec3 v{g.velocity.x + w.y * r.z - w.z * r.y, g.velocity.y + w.z * r.x - w.x * r.z,
               g.velocity.z + w.x * r.y - w.y * r.x};
  return {units.velocity_to_lattice(v.x), units.velocity_to_lattice(v.y),
          units.velocity_to_lattice(v.z)};
}

// The grains in the order of the cells holding their centres (clamped into the grid), ties by
// list index: neighbouring grains touch the same rows of the per-cell arrays, which then stay
// in cache (in list order the grains jump through the grid: a cache miss per row).
void sort_grains(const Grid& grid, std::span<const GrainState> grains, GrainMap& map) {
  map.order.resize(grains.size());
  for (std::size_t gi = 0; gi < grains.size(); ++gi) {
    const Vec3& p = grains[gi].position;
    auto cell = [&](double c, double o, int n) {
      return std::size_t(std::clamp(std::floor((c - o) / grid.dx), 0.0, double(n - 1)));
    };
    const std::size_t key =
        cell(p.x, grid.origin.x, grid.nx) +
        std::size_t(grid.nx) * (cell(p.y, grid.origin.y, grid.ny) +
                                std::size_t(grid.ny) * cell(p.z, grid.origin.z, grid.nz));
    map.order[gi] = {key, std::int32_t(gi)};
  }
  std::sort(map.order.begin(), map.order.end());
}

}  // namespace

void map_grains(const Grid& grid, const std::vector<Cell>& flag, const Units& units,
                std::span<const GrainState> grains, GrainMap& map) {
  check_all(grains, map.ids);  // all checks before `map` changes
  const std::size_t cells = grid.cells(), n = grains.size();
  if (map.slot_of_cell.size() != cells) {
    map.slot_of_cell.assign(cells, -1);
  } else {
    for (std::size_t c : map.cell) map.slot_of_cell[c] = -1;
  }
  map.claims.clear();
  sort_grains(grid, grains, map);
  // Per grain, the cells of its bounding box whose centre lies inside it claim it: a cell goes
  // to the smallest (distance^2, list index), whatever the visiting order.
  const double dx = grid.dx;
  for (const auto& [key, gi32] : map.order) {
    const GrainState& g = grains[std::size_t(gi32)];
    const Vec3& p = g.position;
    // Cell range of the bounding box, clamped in floating point before the cast (a grain far
    // outside the grid must not overflow an int).
    auto lo = [&](double c, double o, int cells_n) {
      return int(std::clamp(std::floor((c - g.radius - o) / dx - 0.5), 0.0, double(cells_n)));
    };
    auto hi = [&](double c, double o, int cells_n) {
      return int(std::clamp(std::ceil((c + g.radius - o) / dx - 0.5), -1.0, double(cells_n - 1)));
    };
    const int x0 = lo(p.x, grid.origin.x, grid.nx), x1 = hi(p.x, grid.origin.x, grid.nx);
    const int y0 = lo(p.y, grid.origin.y, grid.ny), y1 = hi(p.y, grid.origin.y, grid.ny);
    const int z0 = lo(p.z, grid.origin.z, grid.nz), z1 = hi(p.z, grid.origin.z, grid.nz);
    const double r2 = g.radius * g.radius;
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          // The distance first: most cells of the bounding box are outside the sphere, and the
          // flag and slot loads are the expensive part.
          const Vec3 c = grid.centre(x, y, z);
          const Vec3 r{c.x - p.x, c.y - p.y, c.z - p.z};
          const double d2 = r.x * r.x + r.y * r.y + r.z * r.z;
          if (d2 > r2) continue;
          const std::size_t idx = grid.index(x, y, z);
          if (flag[idx] == Cell::kWall || flag[idx] == Cell::kOutflow) continue;
          // slot_of_cell holds the index of the cell's claim until the slots are laid out.
          std::int32_t& k = map.slot_of_cell[idx];
          if (k < 0) {
            k = std::int32_t(map.claims.size());
            map.claims.push_back({idx, c, gi32, d2});
          } else {
            GrainMap::Claim& cl = map.claims[std::size_t(k)];
            if (d2 < cl.best || (d2 == cl.best && gi32 < cl.grain)) {
              cl.grain = gi32;
              cl.best = d2;
            }
          }
        }
  }
  // The slots in the canonical layout, one per claimed cell in increasing cell index: counting
  // sort by row, then by x within the row (a few cells per row and grain).
  const std::size_t slots = map.claims.size(), nx = std::size_t(grid.nx);
  const std::size_t rows = std::size_t(grid.ny) * std::size_t(grid.nz);
  map.row_start.assign(rows + 1, 0);
  for (const GrainMap::Claim& c : map.claims) ++map.row_start[c.cell / nx + 1];
  for (std::size_t r = 0; r < rows; ++r) map.row_start[r + 1] += map.row_start[r];
  map.sorted.resize(slots);
  for (std::size_t k = 0; k < slots; ++k)
    map.sorted[std::size_t(map.row_start[map.claims[k].cell / nx]++)] = std::int32_t(k);
  // row_start[r] is now the end of row r; rows are sorted by insertion within themselves.
  std::size_t begin = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t end = std::size_t(map.row_start[r]);
    for (std::size_t i = begin + 1; i < end; ++i) {
      const std::int32_t v = map.sorted[i];
      const std::size_t cv = map.claims[std::size_t(v)].cell;
      std::size_t j = i;
      for (; j > begin && map.claims[std::size_t(map.sorted[j - 1])].cell > cv; --j)
        map.sorted[j] = map.sorted[j - 1];
      map.sorted[j] = v;
    }
    begin = end;
  }
  map.cell.resize(slots);
  map.grain.resize(slots);
  map.arm.resize(slots);
  map.velocity.resize(slots);
  for (std::size_t s = 0; s < slots; ++s) {
    const GrainMap::Claim& c = map.claims[std::size_t(map.sorted[s])];
    const GrainState& g = grains[std::size_t(c.grain)];
    const Vec3 r{c.centre.x - g.position.x, c.centre.y - g.position.y, c.centre.z - g.position.z};
    map.slot_of_cell[c.cell] = std::int32_t(s);
    map.cell[s] = c.cell;
    map.grain[s] = c.grain;
    map.arm[s] = r;
    map.velocity[s] = rigid_velocity(units, g, r);
  }
  // Slots per grain (counting sort: increasing slot, i.e. cell index, within a grain).
  map.first.assign(n + 1, 0);
  for (std::int32_t gi : map.grain) ++map.first[std::size_t(gi) + 1];
  for (std::size_t i = 0; i < n; ++i) map.first[i + 1] += map.first[i];
  map.slots.resize(slots);
  map.row_start.assign(map.first.begin(), map.first.end() - 1);  // reused: fill positions
  for (std::size_t s = 0; s < slots; ++s)
    map.slots[std::size_t(map.row_start[std::size_t(map.grain[s])]++)] = std::int32_t(s);
}

void update_grain_velocities(const Units& units, std::span<const GrainState> grains,
                             GrainMap& map) {
  check_all(grains, map.ids);
  const std::size_t n = map.cell.size();
  map.velocity.resize(n);
#pragma omp parallel for schedule(static) if (n >= kParallelSlots)
  for (std::size_t s = 0; s < n; ++s)
    map.velocity[s] = rigid_velocity(units, grains[map.grain[s]], map.arm[s]);
}

}  // namespace dfb::lbm
