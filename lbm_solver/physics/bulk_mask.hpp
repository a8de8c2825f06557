#pragma once
// Row helpers of sweep_general. fluid_extent: where a row's liquid and interface cells lie.
// Bulk mask of one row: bm[x] = 1 where the cell is liquid and every one of
// its 18 source cells (frow[q][x - c_qx], q = 1..18) is liquid or interface, else 0.
// Eight cells per 64-bit word: the fluid part of a free-surface row is often shorter than one
// vector register of flags, so a vectorized byte loop ran its scalar tail (a fifth of the dam
// break's sweep, docs/lbm-performance.md "branch lbm-fs").
// Per byte b, with gas 0, liquid 1, interface 2, wall 3, outflow 4 (state.hpp): bit 0 of
// b ^ (b >> 1) is "liquid or interface", bit 0 of b & ~(b >> 1) is "liquid".
//
// Pre: v0 >= 1 and v1 <= (length of every row) - 1, so that frow[q][v0 - 1 .. v1] exist; every
//      flag is one of the five values above.
// Post: bm[v0 .. v1 - 1] set; nothing else written.

#include <cstdint>
#include <cstring>

#include "lbm_solver/physics/collide_block.hpp"
#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

inline bool is_fluid(Cell c) {
  return c == Cell::kLiquid || c == Cell::kInterface;
}

// [lo, hi): the liquid and interface cells of a row lie inside (lo == hi: none). Eight flags at
// a time: liquid (1) and interface (2) are the only flags whose two low bits differ.
inline void fluid_extent(const Cell* row, int nx, int& lo, int& hi) {
  auto word_has_fluid = [&](int x) {
    std::uint64_t w;
    std::memcpy(&w, row + x, 8);
    return ((w ^ (w >> 1)) & 0x0101010101010101ULL) != 0;
  };
  lo = 0;
  while (lo + 8 <= nx && !word_has_fluid(lo)) lo += 8;
  while (lo < nx && !is_fluid(row[lo])) ++lo;
  hi = nx;
  if (lo == nx) return;
  while (hi - 8 >= lo && !word_has_fluid(hi - 8)) hi -= 8;
  while (!is_fluid(row[hi - 1])) --hi;
}

inline void bulk_mask(const Cell* self, const Cell* const* frow, int v0, int v1, std::uint8_t* bm) {
  constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
  auto word = [&](int x) DFB_LBM_INLINE {
    std::uint64_t s;
    std::memcpy(&s, self + x, 8);
    std::uint64_t ok = s & ~(s >> 1);
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      if constexpr (decltype(q)::value != 0) {
        std::uint64_t w;
        std::memcpy(&w, frow[q] + x - kC[q][0], 8);
        ok &= w ^ (w >> 1);
      }
    });
    ok &= kOnes;
    std::memcpy(bm + x, &ok, 8);
  };
  int x = v0;
  for (; x + 8 <= v1; x += 8) word(x);
  if (x < v1 && v1 - v0 >= 8) {
    word(v1 - 8);  // overlaps the last word: the same bytes again
    return;
  }
  for (; x < v1; ++x) {
    bool ok = self[x] == Cell::kLiquid;
    for (int q = 1; q < kQ; ++q) {
      const Cell c = frow[q][x - kC[q][0]];
      ok = ok && (c == Cell::kLiquid || c == Cell::kInterface);
    }
    bm[x] = std::uint8_t(ok);
  }
}

}  // namespace dfb::lbm
