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
  const std::size_t fs = g.stride();
  if (!pushed || q == 0) return std::size_t(q) * fs + i;
  int c[3] = {int(i % std::size_t(g.nx)), int(i / std::size_t(g.nx) % std::size_t(g.ny)),
              int(i / (std::size_t(g.nx) * std::size_t(g.ny)))};
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int a = 0; a < 3; ++a) {
    c[a] += kC[q][a];
    if (c[a] >= 0 && c[a] < n[a]) continue;
    if (!g.periodic[a]) return std::size_t(q) * fs + i;
    c[a] = wrap(c[a], n[a]);
  }
  return std::size_t(opposite(q)) * fs + g.index(c[0], c[1], c[2]);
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
