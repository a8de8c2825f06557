#pragma once
// Free-surface cell conversions after a sweep (Koerner et al. 2005, Thuerey 2007), serial and
// in index order so the result is deterministic.
//   interface -> liquid  if mass > (1 + kappa) rho, or the cell has no gas neighbour;
//   interface -> gas     if mass < -kappa rho.
// Gas neighbours of new liquid cells become interface cells (f = equilibrium of the neighbours'
// mean density and velocity, mass 0); liquid neighbours of new gas cells become interface cells
// (mass = density). A pending interface->gas conversion next to a new liquid cell is cancelled.
// The excess mass (m - rho for new liquid, m for new gas) is shared equally among the
// neighbouring interface cells that do not convert. Without such a neighbour a new liquid cell
// keeps its excess in its own distributions (f += w excess), and a new gas cell is not converted
// (an isolated cell keeps its mass). Mass is therefore conserved to round-off. Finally a
// droplet (at most 8 interface cells, none next to a liquid cell) gives its mass to the
// nearest other interface cell within two cells and becomes gas, or, with none there, is
// brought to rest.
//
// Pre:  s.f holds the post-sweep distributions, other the previous buffer, rho the densities
//       the sweep computed for every liquid and interface cell.
// Post: flags, mass and fill consistent (no liquid cell touches a gas cell); f of every gas cell
//       is zero in both buffers.

#include <cstdint>
#include <vector>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

struct ConversionCounts {
  std::int64_t to_liquid = 0, to_gas = 0, new_interface = 0, isolated_kept = 0,
               droplet_cells_merged = 0, droplet_cells_stopped = 0;
};

// Scratch of convert_cells, kept between calls: a call allocates nothing once the sizes are
// reached and costs a word-wise pass over the flags plus work per interface cell (no pass over
// every cell's mass, fill or marks).
struct ConversionScratch {
  struct Site {
    std::size_t idx;
    int x, y, z;
  };
  std::vector<std::uint8_t> mark;  // per cell, all zero between calls
  std::vector<Site> interface, added, visit;
  std::vector<std::size_t> gone;     // cells that became gas
  std::vector<std::size_t> changed;  // fluid cells whose distributions were changed
  std::vector<std::size_t> to_liquid, to_gas, fresh, seen, cluster, liquid;
};

// Every interface cell of s in index order, with its coordinates (eight flags at a time:
// interface is the only flag equal to 2).
void collect_interface(const State& s, std::vector<ConversionScratch::Site>& out);

// pushed: s.f is in the pushed layout of f_index() (between the steps of an AA pair); other
// is then unused but still zeroed at new gas cells.
ConversionCounts convert_cells(State& s, std::vector<double>& other, std::vector<double>& rho,
                               const LatticeModel& m, ConversionScratch& scratch,
                               bool pushed = false);

// Neighbours of cell (x,y,z) in the 18 non-rest directions, honouring periodicity; faces that
// are not periodic have no neighbour beyond them. fn(q, neighbour_index).
template <class Fn>
void for_each_neighbour(const Grid& g, int x, int y, int z, Fn&& fn) {
  for (int q = 1; q < kQ; ++q) {
    int c[3] = {x + kC[q][0], y + kC[q][1], z + kC[q][2]};
    const int n[3] = {g.nx, g.ny, g.nz};
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
      if (c[a] < 0 || c[a] >= n[a]) {
        if (!g.periodic[a]) ok = false;
        c[a] = (c[a] + n[a]) % n[a];
      }
    }
    if (ok) fn(q, g.index(c[0], c[1], c[2]));
  }
}

}  // namespace dfb::lbm
