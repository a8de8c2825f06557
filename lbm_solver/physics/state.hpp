#pragma once
// Lattice geometry and the complete solver state as plain arrays. A driver may read and write
// every array (checkpoint/restore); continuing from a restored State is bit-identical to an
// uninterrupted run (tests/lbm/test_restart.cpp).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lbm_solver/physics/lattice.hpp"

namespace dfb::lbm {

// Grids smaller than this run their sweeps on one thread: forking costs more than it saves.
inline constexpr std::size_t kParallelMin = 16384;

enum class Cell : std::uint8_t { kGas = 0, kLiquid = 1, kInterface = 2, kWall = 3, kOutflow = 4 };

// Regular grid. Cell (x,y,z) has its centre at origin + (x+1/2, y+1/2, z+1/2) * dx [m].
// A non-periodic face behaves as a resting no-slip wall unless cells there are flagged otherwise.
struct Grid {
  int nx = 1, ny = 1, nz = 1;
  double dx = 1.0;
  Vec3 origin;
  bool periodic[3] = {false, false, false};

  std::size_t cells() const { return std::size_t(nx) * ny * nz; }
  // Distance [doubles] between the direction arrays of State::f: the cell count rounded up to
  // whole 4 KiB pages plus three cache lines. With a stride of whole pages (e.g. 128 x 128 x 64
  // or 160 x 40 x 64 cells) the 19 loads and stores of a cell all fall into the same L1 set and
  // alias at the same 4 KiB offset: the box kernel ran 2.3x slower in cache and 1.3x slower out
  // of cache (docs/lbm.md section 15). The stride is a multiple of 8 doubles (64 B), so all
  // directions of a row share one vector alignment.
  std::size_t stride() const { return (cells() + 511) / 512 * 512 + 24; }
  std::size_t index(int x, int y, int z) const {
    return std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * z);
  }
  Vec3 centre(int x, int y, int z) const {
    return {origin.x + (x + 0.5) * dx, origin.y + (y + 0.5) * dx, origin.z + (z + 0.5) * dx};
  }
};

// Throws std::invalid_argument unless all sizes are >= 1 and dx > 0.
void validate(const Grid& g);

// Index in State::f of the post-collision f_q of cell i. In the usual layout q * stride + i.
// In the pushed layout, which the in-place sweep leaves after the first step of an AA pair
// (sweep_general.hpp, SweepMode::kPush; Solver keeps it between advance() calls), the value
// was sent on towards its destination and lies in slot opp(q) of cell i + c_q, or in slot q of
// i itself where i + c_q is beyond a closed face.
std::size_t f_index(const Grid& g, bool pushed, int q, std::size_t i);
// The same for cell (x, y, z), without dividing.
std::size_t f_index(const Grid& g, bool pushed, int q, int x, int y, int z);
// All 19 at once for cell i (its coordinates decoded once): at[q] = f_index(g, pushed, q, i).
void f_slots(const Grid& g, bool pushed, std::size_t i, std::size_t at[kQ]);

struct State;
// The 19 post-collision values of cell (x, y, z) in either layout.
void load_cell(const State& s, bool pushed, int x, int y, int z, double out[kQ]);
// Brings a pushed layout back to the usual one in place: the two slots of each AA pair (slot q
// of x and slot opp(q) of x + c_q) trade their values, and the slots of cells that are neither
// liquid nor interface are zeroed (as the usual layout has them). One pass over f.
void unpush(State& s);

// Neighbour coordinate along one axis of n cells for offset d in {-1,0,1} at entry
// (d+1)*n + i, or -1 beyond a closed face.
std::vector<int> axis_table(int n, bool periodic);

struct State {
  Grid grid;
  // Post-collision distributions, structure of arrays: f[q * grid.stride() + index], size
  // kQ * grid.stride(). Cells that are neither liquid nor interface, and the padding between
  // the direction arrays, hold zeros.
  std::vector<double> f;
  std::vector<Cell> flag;
  // Fluid mass per cell (lattice units): density for liquid, tracked mass for interface, else 0.
  std::vector<double> mass;
  // Fill level mass/density: 1 liquid, (0,1) interface (may overshoot by fs_kappa), 0 otherwise.
  std::vector<double> fill;
  // Wall cells: index into wall_velocity (lattice units); tag 0 is a resting wall.
  std::vector<std::uint8_t> wall_tag;
  std::vector<Vec3> wall_velocity{Vec3{}};
  std::int64_t step = 0;
  double outflow_mass = 0.0;  // lattice mass that left through outflow cells, cumulative
  std::uint64_t clamp_low = 0, clamp_high = 0;  // cumulative tau clamp counts

  // All cells gas, f zero.
  explicit State(const Grid& g);
  State() = default;
};

}  // namespace dfb::lbm
