#include "lbm_solver/physics/free_surface.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace dfb::lbm {
namespace {

enum Mark : std::uint8_t { kNone = 0, kToLiquid = 1, kToGas = 2, kNewInterface = 3 };

using Site = ConversionScratch::Site;

struct Xyz {
  int x, y, z;
};

Xyz coords(const Grid& g, std::size_t idx) {
  const int x = int(idx % g.nx);
  const std::size_t r = idx / g.nx;
  return {x, int(r % g.ny), int(r / g.ny)};
}

// The 18 neighbours of a cell as for_each_neighbour() visits them, with the index offsets
// precomputed for cells away from the grid faces (most interface cells).
struct Neighbours {
  const Grid& g;
  std::ptrdiff_t off[kQ];
  explicit Neighbours(const Grid& grid) : g(grid) {
    for (int q = 0; q < kQ; ++q)
      off[q] = kC[q][0] + std::ptrdiff_t(g.nx) * (kC[q][1] + std::ptrdiff_t(g.ny) * kC[q][2]);
  }
  template <class Fn>
  void operator()(std::size_t idx, int x, int y, int z, Fn&& fn) const {
    if (x > 0 && x < g.nx - 1 && y > 0 && y < g.ny - 1 && z > 0 && z < g.nz - 1) {
      for (int q = 1; q < kQ; ++q) fn(std::size_t(std::ptrdiff_t(idx) + off[q]));
    } else {
      for_each_neighbour(g, x, y, z, [&](int, std::size_t nb) { fn(nb); });
    }
  }
  template <class Fn>
  void operator()(std::size_t idx, Fn&& fn) const {
    const Xyz c = coords(g, idx);
    (*this)(idx, c.x, c.y, c.z, fn);
  }
};

// Cells within `r` cells of idx along every axis (a (2r+1)^3 box without idx), honouring
// periodicity; in z, y, x order, so callers are deterministic.
template <class Fn>
void box_neighbours(const Grid& g, std::size_t idx, int r, Fn&& fn) {
  const Xyz c = coords(g, idx);
  const int dims[3] = {g.nx, g.ny, g.nz};
  for (int dz = -r; dz <= r; ++dz)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        int p[3] = {c.x + dx, c.y + dy, c.z + dz};
        bool ok = true;
        for (int a = 0; a < 3; ++a) {
          if (p[a] >= 0 && p[a] < dims[a]) continue;
          if (!g.periodic[a] || dims[a] <= 2 * r) ok = false;
          p[a] = (p[a] + dims[a]) % dims[a];
        }
        if (ok) fn(g.index(p[0], p[1], p[2]));
      }
}

// A droplet: a cluster of at most kDropletCells interface cells, none with a liquid neighbour,
// left behind by a breaking surface. Such a cluster exchanges almost no mass by streaming and
// gravity accelerates it without bound. Its mass goes to the nearest other interface cell within
// two cells of it (squared distance, then index order: deterministic) and its cells become gas;
// mass is conserved exactly. Without such a cell it stays, brought to rest (equilibrium at its
// density, zero velocity). Larger interface-only clusters (thin films) are left alone.
// sc.visit: every interface cell, in index order (duplicates allowed); sc.mark all zero.
constexpr int kDropletCells = 8;

void merge_droplets(State& s, std::vector<double>& other, std::vector<double>& rho,
                    const LatticeModel& m, ConversionScratch& sc, ConversionCounts& cnt,
                    bool pushed) {
  const Grid& g = s.grid;
  const Neighbours nbs(g);
  const std::size_t n = g.cells(), fs = g.stride();
  std::vector<std::uint8_t>& seen = sc.mark;
  sc.seen.clear();  // the cells marked in `seen`, reset at the end
  auto mark_seen = [&](std::size_t i) {
    seen[i] = 1;
    sc.seen.push_back(i);
  };
  auto liquid_next = [&](std::size_t i) {
    bool any = false;
    nbs(i, [&](std::size_t nb) { any = any || s.flag[nb] == Cell::kLiquid; });
    return any;
  };
  std::vector<std::size_t>& cluster = sc.cluster;
  for (const Site& site : sc.visit) {
    const std::size_t i = site.idx;
    if (s.flag[i] != Cell::kInterface || seen[i]) continue;
    bool liquid = false;
    nbs(i, site.x, site.y, site.z,
        [&](std::size_t nb) { liquid = liquid || s.flag[nb] == Cell::kLiquid; });
    if (liquid) continue;
    cluster.assign(1, i);
    mark_seen(i);
    bool droplet = true;
    for (std::size_t k = 0; k < cluster.size() && droplet; ++k) {
      nbs(cluster[k], [&](std::size_t nb) {
        if (!droplet || s.flag[nb] != Cell::kInterface || seen[nb]) return;
        mark_seen(nb);
        if (liquid_next(nb) || cluster.size() == kDropletCells) droplet = false;
        cluster.push_back(nb);
      });
    }
    if (!droplet) continue;
    std::size_t best = n;
    int best_d2 = 1 << 30;
    for (std::size_t c : cluster) {
      const Xyz x = coords(g, c);
      box_neighbours(g, c, 2, [&](std::size_t j) {
        if (s.flag[j] != Cell::kInterface) return;
        if (std::find(cluster.begin(), cluster.end(), j) != cluster.end()) return;
        const Xyz y = coords(g, j);
        // Distance on the torus for periodic axes (the box never exceeds half a period).
        auto d = [](int a, int b, int len) {
          return std::min(std::abs(a - b), len - std::abs(a - b));
        };
        const int dx = d(x.x, y.x, g.nx), dy = d(x.y, y.y, g.ny), dz = d(x.z, y.z, g.nz);
        const int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 < best_d2 || (d2 == best_d2 && j < best)) {
          best = j;
          best_d2 = d2;
        }
      });
    }
    for (std::size_t c : cluster) {
      if (best < n) {
        s.mass[best] += s.mass[c];
        s.flag[c] = Cell::kGas;
        s.mass[c] = 0.0;
        s.fill[c] = 0.0;
        std::size_t at[kQ];
        f_slots(g, pushed, c, at);
        for (int q = 0; q < kQ; ++q) s.f[at[q]] = other[q * fs + c] = 0.0;
        sc.gone.push_back(c);
        ++cnt.droplet_cells_merged;
      } else {
        const double u[3] = {-0.5 * m.g[0], -0.5 * m.g[1], -0.5 * m.g[2]};  // post-collision
        double feq[kQ];
        equilibrium(rho[c], u, feq);
        std::size_t at[kQ];
        f_slots(g, pushed, c, at);
        for (int q = 0; q < kQ; ++q) s.f[at[q]] = feq[q];
        sc.changed.push_back(c);
        ++cnt.droplet_cells_stopped;
      }
    }
  }
  for (std::size_t i : sc.seen) seen[i] = 0;
}

}  // namespace

void collect_interface(const State& s, std::vector<ConversionScratch::Site>& out) {
  const Grid& g = s.grid;
  constexpr std::uint64_t kOnes = 0x0101010101010101ULL, kHigh = 0x8080808080808080ULL;
  out.clear();
  const Cell* fl = s.flag.data();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y) {
      const std::size_t row = g.index(0, y, z);
      int x = 0;
      for (; x + 8 <= g.nx; x += 8) {
        std::uint64_t w;
        std::memcpy(&w, fl + row + x, 8);
        const std::uint64_t t = w ^ (2 * kOnes);  // zero bytes where the flag is 2
        if (((t - kOnes) & ~t & kHigh) == 0) continue;
        for (int k = x; k < x + 8; ++k)
          if (fl[row + k] == Cell::kInterface) out.push_back({row + k, k, y, z});
      }
      for (; x < g.nx; ++x)
        if (fl[row + x] == Cell::kInterface) out.push_back({row + x, x, y, z});
    }
}

ConversionCounts convert_cells(State& s, std::vector<double>& other, std::vector<double>& rho,
                               const LatticeModel& m, ConversionScratch& sc, bool pushed) {
  const Grid& g = s.grid;
  const Neighbours nbs(g);
  const std::size_t n = g.cells(), fs = g.stride();
  if (sc.mark.size() != n) sc.mark.assign(n, kNone);
  std::vector<std::uint8_t>& mark = sc.mark;
  ConversionCounts cnt;
  std::vector<std::size_t>&to_liquid = sc.to_liquid, &to_gas = sc.to_gas, &fresh = sc.fresh;
  to_liquid.clear();
  to_gas.clear();
  fresh.clear();
  sc.added.clear();  // cells that become interface cells (fresh ones, liquid next to new gas)
  sc.gone.clear();   // cells that become gas
  sc.changed.clear();
  collect_interface(s, sc.interface);
  for (const Site& c : sc.interface) {
    const std::size_t i = c.idx;
    bool has_gas = false;
    nbs(i, c.x, c.y, c.z, [&](std::size_t nb) { has_gas = has_gas || s.flag[nb] == Cell::kGas; });
    if (s.mass[i] > (1.0 + m.fs_kappa) * rho[i] || !has_gas) {
      mark[i] = kToLiquid;
      to_liquid.push_back(i);
    } else if (s.mass[i] < -m.fs_kappa * rho[i]) {
      mark[i] = kToGas;
      to_gas.push_back(i);
    }
  }
  // New interface cells around new liquid cells; cancel neighbouring interface->gas.
  for (std::size_t i : to_liquid) {
    nbs(i, [&](std::size_t nb) {
      if (s.flag[nb] == Cell::kGas && mark[nb] != kNewInterface) {
        mark[nb] = kNewInterface;
        fresh.push_back(nb);
      } else if (mark[nb] == kToGas) {
        mark[nb] = kNone;
      }
    });
  }
  for (std::size_t i : fresh) {
    double rs = 0, us[3] = {0, 0, 0};
    int cnt_nb = 0;
    nbs(i, [&](std::size_t nb) {
      const Cell c = s.flag[nb];
      if ((c != Cell::kLiquid && c != Cell::kInterface) || mark[nb] == kNewInterface) return;
      double fc[kQ], r, j[3];
      std::size_t at[kQ];
      f_slots(g, pushed, nb, at);
      for (int q = 0; q < kQ; ++q) fc[q] = s.f[at[q]];
      moments(fc, r, j);
      rs += r;
      for (int a = 0; a < 3; ++a) us[a] += j[a] / r - 0.5 * m.g[a];  // post-collision f
      ++cnt_nb;
    });
    const double r = cnt_nb ? rs / cnt_nb : m.gas_density;
    const double u[3] = {cnt_nb ? us[0] / cnt_nb : 0.0, cnt_nb ? us[1] / cnt_nb : 0.0,
                         cnt_nb ? us[2] / cnt_nb : 0.0};
    double feq[kQ];
    equilibrium(r, u, feq);
    std::size_t at[kQ];
    f_slots(g, pushed, i, at);
    for (int q = 0; q < kQ; ++q) s.f[at[q]] = feq[q];
    sc.changed.push_back(i);
    s.flag[i] = Cell::kInterface;
    s.mass[i] = 0.0;
    rho[i] = r;
    sc.added.push_back({i, 0, 0, 0});
    ++cnt.new_interface;
  }
  // Liquid neighbours of new gas cells become interface cells.
  for (std::size_t i : to_gas) {
    if (mark[i] != kToGas) continue;
    nbs(i, [&](std::size_t nb) {
      if (s.flag[nb] == Cell::kLiquid && mark[nb] == kNone) {
        s.flag[nb] = Cell::kInterface;
        sc.added.push_back({nb, 0, 0, 0});
      }
    });
  }
  auto recipients = [&](std::size_t i, std::size_t* out) {
    int k = 0;
    nbs(i, [&](std::size_t nb) {
      if (s.flag[nb] == Cell::kInterface && (mark[nb] == kNone || mark[nb] == kNewInterface))
        out[k++] = nb;
    });
    return k;
  };
  std::size_t rec[kQ];
  for (std::size_t i : to_gas) {  // isolated cells keep their mass and stay interface
    if (mark[i] == kToGas && recipients(i, rec) == 0) {
      mark[i] = kNone;
      ++cnt.isolated_kept;
    }
  }
  for (std::size_t i : to_liquid) {
    const double excess = s.mass[i] - rho[i];
    const int k = recipients(i, rec);
    s.flag[i] = Cell::kLiquid;
    if (k > 0) {
      for (int r = 0; r < k; ++r) s.mass[rec[r]] += excess / k;
      s.mass[i] = rho[i];
    } else {
      // No interface neighbour: typically the last cell of a collapsing gas pocket, nearly
      // empty (excess ~ -rho). Kept in its own distributions that deficit would leave a cell of
      // density ~0 and blow up, so it is shared by the cell and the liquid cells within two
      // cells of it, as a density change of at most 1/125 per cell that then relaxes as a
      // pressure wave. Mass is conserved exactly.
      std::vector<std::size_t>& liq = sc.liquid;
      liq.clear();
      box_neighbours(g, i, 2, [&](std::size_t nb) {
        if (s.flag[nb] == Cell::kLiquid && mark[nb] == kNone) liq.push_back(nb);
      });
      const double share = excess / double(liq.size() + 1);
      std::size_t at[kQ];
      f_slots(g, pushed, i, at);
      for (int q = 0; q < kQ; ++q) s.f[at[q]] += kW[q] * share;
      sc.changed.push_back(i);
      rho[i] += share;
      s.mass[i] = rho[i];
      for (std::size_t nb : liq) {
        f_slots(g, pushed, nb, at);
        for (int q = 0; q < kQ; ++q) s.f[at[q]] += kW[q] * share;
        sc.changed.push_back(nb);
        rho[nb] += share;
        s.mass[nb] += share;
      }
    }
    s.fill[i] = 1.0;
    ++cnt.to_liquid;
  }
  for (std::size_t i : to_gas) {
    if (mark[i] != kToGas) continue;
    const int k = recipients(i, rec);
    for (int r = 0; r < k; ++r) s.mass[rec[r]] += s.mass[i] / k;
    s.flag[i] = Cell::kGas;
    s.mass[i] = 0.0;
    s.fill[i] = 0.0;
    std::size_t at[kQ];
    f_slots(g, pushed, i, at);
    for (int q = 0; q < kQ; ++q) s.f[at[q]] = other[q * fs + i] = 0.0;
    sc.gone.push_back(i);
    ++cnt.to_gas;
  }
  // Every mark set above belongs to one of these cells: back to all zero.
  for (std::size_t i : to_liquid) mark[i] = kNone;
  for (std::size_t i : to_gas) mark[i] = kNone;
  for (std::size_t i : fresh) mark[i] = kNone;
  // The interface cells now, in index order: the earlier ones (some converted since) merged with
  // the added ones; merge_droplets and the fill levels below skip the others.
  for (Site& a : sc.added) {
    const Xyz c = coords(g, a.idx);
    a = {a.idx, c.x, c.y, c.z};
  }
  auto by_index = [](const Site& a, const Site& b) { return a.idx < b.idx; };
  std::sort(sc.added.begin(), sc.added.end(), by_index);
  sc.visit.resize(sc.interface.size() + sc.added.size());
  std::merge(sc.interface.begin(), sc.interface.end(), sc.added.begin(), sc.added.end(),
             sc.visit.begin(), by_index);
  merge_droplets(s, other, rho, m, sc, cnt, pushed);
  if (pushed) {
    // A new gas cell's own slots, in the pushed layout, hold what its fluid neighbours sent it
    // (read and zeroed by them in the second step) and, towards the others, its own stale
    // values of the step before, which nobody sent over: zeroed here, so that the pair leaves
    // gas cells at zero.
    for (std::size_t i : sc.gone) {
      const Xyz c = coords(g, i);
      for_each_neighbour(g, c.x, c.y, c.z, [&](int q, std::size_t nb) {
        if (s.flag[nb] != Cell::kLiquid && s.flag[nb] != Cell::kInterface) s.f[q * fs + i] = 0.0;
      });
    }
  }
  for (const Site& c : sc.visit) {
    if (s.flag[c.idx] == Cell::kInterface) s.fill[c.idx] = s.mass[c.idx] / rho[c.idx];
  }
  return cnt;
}

}  // namespace dfb::lbm
