#pragma once
// Immersed grains (simplified IBM of the paper): every cell whose centre lies inside a grain is
// forced towards the grain's rigid-body velocity v + omega x r with p = rho (u_g - u_f) (lattice
// force density on the fluid) and relaxed with grain_tau; the grain receives -sum p and
// torque sum r x (-p). See docs/lbm.md for why this sign, not the paper's printed one.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/state.hpp"
#include "lbm_solver/physics/units.hpp"

namespace dfb::lbm {

// Grain state at a window start, SI.
struct GrainState {
  std::int64_t id = 0;
  double radius = 0;      // [m]
  Vec3 position;          // centre [m]
  Vec3 velocity;          // [m/s]
  Vec3 angular_velocity;  // [rad/s]
};

// Hydrodynamic load on one grain, SI, averaged over the steps of a window.
struct GrainLoad {
  std::int64_t id = 0;
  Vec3 force;   // [N]
  Vec3 torque;  // [N m] about the grain centre
};

// Cells covered by grains: per cell a slot (or -1); per slot its grain, lever arm and velocity.
// Canonical layout: the slots in increasing cell index (the order in which the sweep meets
// them). The per-grain force and torque sums run over a grain's slots in order, i.e. its cells
// in increasing index: the same bits however the grains are listed or visited.
struct GrainMap {
  std::vector<std::int32_t> slot_of_cell;  // size cells
  std::vector<std::size_t> cell;           // per slot
  std::vector<std::int32_t> grain;         // per slot: index into the grain list
  std::vector<Vec3> arm;                   // per slot: cell centre - grain centre [m]
  std::vector<Vec3> velocity;              // per slot: rigid-body velocity, lattice units
  // The slots of grain i, increasing: slots[first[i]] .. slots[first[i + 1] - 1] (size grains + 1
  // and size of cell): per-grain sums in a fixed order, in parallel over the grains.
  std::vector<std::int32_t> first, slots;
  // Scratch of map_grains, kept so that a call allocates nothing once the sizes are reached:
  // per claimed cell the owner search's best (distance^2, grain); the layout's counting sort;
  // the grains by centre cell; the id checks.
  struct Claim {
    std::size_t cell;
    Vec3 centre;
    std::int32_t grain;
    double best;
  };
  std::vector<Claim> claims;
  std::vector<std::int32_t> row_start, sorted;
  std::vector<std::pair<std::size_t, std::int32_t>> order;
  std::vector<std::pair<std::int64_t, std::int32_t>> ids;
};

// Validates every grain (finite values, radius > 0, unique ids) and voxelizes: a cell belongs to
// the grain whose centre is nearest among those containing the cell centre (ties: the earlier
// grain). Wall and outflow cells are skipped. Throws std::invalid_argument naming the grain id
// and the bad field, leaving `map` unchanged. Reuses `map`'s storage (per-cell arrays of the
// grid's size, the rest proportional to the covered cells).
void map_grains(const Grid& grid, const std::vector<Cell>& flag, const Units& units,
                std::span<const GrainState> grains, GrainMap& map);

// Validates `grains` as map_grains does and recomputes only the slot velocities: for grains with
// the radii and positions, in the same order, of the call that built `map` (same grid and wall
// flags); the map is then the one map_grains would build.
void update_grain_velocities(const Units& units, std::span<const GrainState> grains, GrainMap& map);

inline GrainMap map_grains(const Grid& grid, const std::vector<Cell>& flag, const Units& units,
                           std::span<const GrainState> grains) {
  GrainMap map;
  map_grains(grid, flag, units, grains, map);
  return map;
}

}  // namespace dfb::lbm
