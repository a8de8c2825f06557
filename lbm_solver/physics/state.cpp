#include "lbm_solver/physics/state.hpp"

#include "lbm_solver/physics/validate.hpp"

namespace dfb::lbm {

void validate(const Grid& g) {
  require_in_range("grid.nx", g.nx, 1, 1 << 20);
  require_in_range("grid.ny", g.ny, 1, 1 << 20);
  require_in_range("grid.nz", g.nz, 1, 1 << 20);
  require_above("grid.dx", g.dx, 0.0);
}

std::size_t f_index(const Grid& g, bool pushed, int q, std::size_t i) {
  if (!pushed || q == 0) return std::size_t(q) * g.stride() + i;
  const std::size_t nx = std::size_t(g.nx), ny = std::size_t(g.ny);
  return f_index(g, pushed, q, int(i % nx), int(i / nx % ny), int(i / (nx * ny)));
}

std::size_t f_index(const Grid& g, bool pushed, int q, int x, int y, int z) {
  const std::size_t fs = g.stride(), i = g.index(x, y, z);
  if (!pushed || q == 0) return std::size_t(q) * fs + i;
  int c[3] = {x, y, z};
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int a = 0; a < 3; ++a) {
    c[a] += kC[q][a];
    if (c[a] >= 0 && c[a] < n[a]) continue;
    if (!g.periodic[a]) return std::size_t(q) * fs + i;
    c[a] = wrap(c[a], n[a]);
  }
  return std::size_t(opposite(q)) * fs + g.index(c[0], c[1], c[2]);
}

namespace {

// f_slots of cell (x, y, z) with index i.
void slots_at(const Grid& g, bool pushed, int x, int y, int z, std::size_t i, std::size_t at[kQ]) {
  const std::size_t fs = g.stride();
  if (!pushed) {
    for (int q = 0; q < kQ; ++q) at[q] = std::size_t(q) * fs + i;
    return;
  }
  if (x > 0 && x + 1 < g.nx && y > 0 && y + 1 < g.ny && z > 0 && z + 1 < g.nz) {
    // Inside: all 18 neighbours exist, none across a face.
    const std::ptrdiff_t sy = g.nx, sz = std::ptrdiff_t(g.nx) * g.ny;
    at[0] = i;
    for (int q = 1; q < kQ; ++q)
      at[q] = std::size_t(std::ptrdiff_t(opposite(q)) * std::ptrdiff_t(fs) + std::ptrdiff_t(i) +
                          kC[q][0] + kC[q][1] * sy + kC[q][2] * sz);
    return;
  }
  for (int q = 0; q < kQ; ++q) at[q] = f_index(g, true, q, x, y, z);
}

bool fluid(Cell c) {
  return c == Cell::kLiquid || c == Cell::kInterface;
}
}  // namespace

void f_slots(const Grid& g, bool pushed, std::size_t i, std::size_t at[kQ]) {
  const std::size_t nx = std::size_t(g.nx), ny = std::size_t(g.ny);
  slots_at(g, pushed, int(i % nx), int(i / nx % ny), int(i / (nx * ny)), i, at);
}

void load_cell(const State& s, bool pushed, int x, int y, int z, double out[kQ]) {
  std::size_t at[kQ];
  slots_at(s.grid, pushed, x, y, z, s.grid.index(x, y, z), at);
  for (int q = 0; q < kQ; ++q) out[q] = s.f[at[q]];
}

void unpush(State& s) {
  const Grid& g = s.grid;
  const std::size_t fs = g.stride();
  double* f = s.f.data();
  const Cell* fl = s.flag.data();
  // Each pair is visited once, from the cell whose direction of the pair is odd (opposite
  // pairs are (1, 2), (3, 4), ...): no two iterations touch the same slot, so the planes can
  // run in parallel and the result is the same for any thread count.
#pragma omp parallel for schedule(static) if (g.cells() >= kParallelMin)
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        const bool own = fluid(fl[i]);
        if (!own) f[i] = 0.0;
        std::size_t slot[kQ];
        slots_at(g, true, x, y, z, i, slot);
        for (int q = 1; q < kQ; ++q) {
          const std::size_t at = slot[q], mine = std::size_t(q) * fs + i;
          if (at == mine) {  // beyond a closed face: in place already
            if (!own) f[mine] = 0.0;
            continue;
          }
          if (q % 2 == 0) continue;  // the pair's other cell visits it
          const std::size_t nb = at - std::size_t(opposite(q)) * fs;
          const double a = f[mine], b = f[at];
          f[mine] = own ? b : 0.0;
          f[at] = fluid(fl[nb]) ? a : 0.0;
        }
      }
}

std::vector<int> axis_table(int n, bool periodic) {
  std::vector<int> t(3 * std::size_t(n));
  for (int d = -1; d <= 1; ++d) {
    for (int i = 0; i < n; ++i) {
      int j = i + d;
      if (j < 0 || j >= n) j = periodic ? (j + n) % n : -1;
      t[std::size_t(d + 1) * n + i] = j;
    }
  }
  return t;
}

namespace {
const Grid& checked(const Grid& g) {
  validate(g);
  return g;
}
}  // namespace

State::State(const Grid& g)
    : grid(checked(g)),
      f(kQ * g.stride(), 0.0),
      flag(g.cells(), Cell::kGas),
      mass(g.cells(), 0.0),
      fill(g.cells(), 0.0),
      wall_tag(g.cells(), 0) {}

}  // namespace dfb::lbm
