// Spatial ordering of the grain rows of World (see WorldConfig::reorder_interval): slabs of
// cells, cells of edge 2 r_max (1 + skin factor) over the grains' bounding box, numbered with
// the longest axis of the box slowest and the shortest fastest (ties by axis x, y, z), ties
// between grains of a cell broken by id. Touching grains are in neighbouring cells, so a pair's
// rows are at most about two cross-sections of the box apart: the sweep's working set is
// those two layers of grains (a few MB at 10^5 grains), streamed in order, and the thread
// blocks are slabs across the longest axis, whose boundary (the cross pairs) is smallest. A
// Morton (Z-order) code, used before 2026-12-14, puts some partners half the rows apart (the
// first split of the code), which at 10^5 grains left the state's arrays missing the caches.
// The order is a function of positions and ids only, not of the previous row order; applying
// it at step counts fixed by the configuration keeps every run, and every restart,
// deterministic.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "dem_solver/physics/world.hpp"

namespace dfb::dem {

bool World::reorder_due() const {
  return cfg_.reorder_interval > 0 && s_.size() >= cfg_.reorder_min_grains &&
         steps_ % cfg_.reorder_interval == 0;
}

void World::reorder_rows() {
  const std::size_t n = s_.size();
  if (n < 2) return;
  Vec3 lo = s_.x[0], hi = s_.x[0];
  double rmax = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = s_.x[k];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    rmax = std::max(rmax, s_.radius[k]);
  }
  // A stray grain far away must not make the numbers overflow: cells are clamped to 2^21 per
  // axis (the key then stays below 2^63); beyond that, far grains share the last cells.
  const double h = std::max(2.0 * rmax * (1.0 + cfg_.skin_factor), 1e-300);
  constexpr double kMaxCell = 2097151.0;
  auto cell = [&](double v, double l) {
    return static_cast<std::uint64_t>(std::clamp(std::floor((v - l) / h), 0.0, kMaxCell));
  };
  // Axes from the longest extent (slowest) to the shortest (fastest); stable: ties keep x, y, z.
  std::array<int, 3> axis{0, 1, 2};
  const Vec3 extent = hi - lo;
  std::stable_sort(axis.begin(), axis.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  const std::uint64_t n_mid = cell(hi[axis[1]], lo[axis[1]]) + 1;
  const std::uint64_t n_fast = cell(hi[axis[2]], lo[axis[2]]) + 1;
  struct Key {
    std::uint64_t code, id;
    std::uint32_t row;
  };
  std::vector<Key> keys(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = s_.x[k];
    const std::uint64_t slow = cell(x[axis[0]], lo[axis[0]]);
    const std::uint64_t mid = cell(x[axis[1]], lo[axis[1]]);
    const std::uint64_t fast = cell(x[axis[2]], lo[axis[2]]);
    keys[k] = {(slow * n_mid + mid) * n_fast + fast, s_.id[k], static_cast<std::uint32_t>(k)};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.code != b.code ? a.code < b.code : a.id < b.id;
  });
  std::vector<std::uint32_t> order(n);
  bool identity = true;
  for (std::size_t k = 0; k < n; ++k) {
    order[k] = keys[k].row;
    identity = identity && order[k] == k;
  }
  if (identity) return;
  s_.permute(order);
  rebuild_index();
  list_valid_ = false;  // rows changed: the pair list, partition and caches are rebuilt
  part_valid_ = false;
}

}  // namespace dfb::dem
