#include "lbm_solver/physics/sweep_general.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

#include "lbm_solver/physics/bulk_lanes.hpp"
#include "lbm_solver/physics/bulk_mask.hpp"
#include "lbm_solver/physics/collide_cell.hpp"

namespace dfb::lbm {

namespace {

using simd::kLanes;

// Non-bulk cells (interface cells, cells next to walls, gas or outflow, the x ends, runs shorter
// than a vector) are pulled one by one into a batch and collided kLanes at a time by the same
// vector code as the bulk (bulk_lanes); lanes are independent, so the batch composition (which
// depends on the thread's rows) does not change any result.
struct Batch {
  alignas(64) double f[kQ][kLanes];
  std::size_t idx[kLanes];
  std::size_t out[kQ][kLanes];  // kPush only: where each post-collision value goes
  double dm[kLanes];
  std::int32_t slot[kLanes];
  std::int32_t snap[kLanes];  // in place: the cell's snapshot index or -1
  bool interface[kLanes];
  int count = 0;
};

template <SweepMode kMode, bool kFs, bool kGrains, bool kRheo, bool kTrt>
void sweep_impl(SweepInput& in) {
  constexpr bool kAa = kMode != SweepMode::kTwoArrays;
  const Grid& g = *in.grid;
  const LatticeModel& m = *in.model;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t n = g.cells(), fs = g.stride();
  std::vector<int> own[3];
  const int* tab[3];
  const int dims[3] = {nx, ny, nz};
  for (int a = 0; a < 3; ++a) {
    if (in.axis[a]) {
      tab[a] = in.axis[a]->data();
    } else {
      own[a] = axis_table(dims[a], g.periodic[a]);
      tab[a] = own[a].data();
    }
  }
  const int *tx = tab[0], *ty = tab[1], *tz = tab[2];
  const double* fin = in.fin;
  double* fout = in.fout;
  std::uint64_t low = 0, high = 0;
  // The vectorized collision evaluates Bingham only; with Herschel-Bulkley every cell takes the
  // scalar path.
  const bool vector_ok = !kRheo || m.rheology.kind == RheologyKind::kBingham;
  BlockParams bp;
  for (int a = 0; a < 3; ++a) bp.g[a] = m.g[a];
  bp.omega = 1.0 / m.tau0;
  bp.omega_m = trt_omega_minus(bp.omega, m.trt_magic);
  bp.magic = m.trt_magic;
  bp.rheology = m.rheology;
  bp.tau_min = m.tau_min;
  bp.tau_max = m.tau_max;
  bp.grain_omega = 1.0 / m.grain_tau;
  // Pulls the distributions of the liquid or interface cell (x, y, z) into f[q * step]: bounce-back
  // from walls (moving: + 6 w_q c_q.u_w) and closed faces, zero gradient from outflow cells (the
  // mass that leaves is added to `outflow`), gas-side reconstruction at interface cells. Returns
  // the mass an interface cell exchanges (0 otherwise).
  // rowbase[q]: index of cell 0 of the source row of direction q, or kNoRow beyond a closed face;
  // pushrow[q]: the same for the row the cell sends direction q to (y + c_y, z + c_z).
  constexpr std::size_t kNoRow = ~std::size_t(0);
  // Where cell (x, idx) sends its post-collision f_q under kPush, and so where its own f_q of
  // the previous step lies under kLocal: slot opp(q) of cell x + c_q, or slot q of the cell itself
  // beyond a closed face (where kLocal reads it back as the bounced-back value). The mapping of
  // f_index() (state.hpp), here from the row tables: f_index divides per call.
  auto push_target = [&](int q, int x, std::size_t idx, const std::size_t* pushrow) {
    const int px = tx[std::size_t(1 + kC[q][0]) * nx + x];
    if (px < 0 || pushrow[q] == kNoRow) return std::size_t(q) * fs + idx;
    return std::size_t(opposite(q)) * fs + pushrow[q] + std::size_t(px);
  };
  auto pull = [&](int x, std::size_t idx, bool interface, const std::size_t* rowbase,
                  const std::size_t* pushrow, double* f, int step, double& outflow,
                  std::int32_t& snap_k) {
    // The cell's own post-collision distributions of the previous step (fo). Two arrays: all
    // loaded. In place: from the snapshot taken before the sweep if the cell has one (interface
    // cells and cells next to outflow cells: the neighbours that share those values overwrite
    // them during the sweep), else read one by one where they lie, which the sweep does only
    // for directions towards walls, closed faces, gas or outflow cells (no neighbour writes
    // there). Under kLocal such a location, in a wall, gas or outflow cell, is zeroed once read
    // (only this cell reads or writes it): the pair leaves non-fluid cells as it found them.
    double fo_buf[kQ];
    const double* fo = fo_buf;
    // In place: the snapshot, looked up only where it is needed (the per-cell index is a cache
    // miss, 11 % of the one-by-one path when looked up for every cell).
    snap_k = -1;
    auto from_snapshot = [&] {
      const std::int32_t k = snap_k = in.snap_of_cell[idx];
      if (k < 0) return;
      for (int q = 0; q < kQ; ++q) fo_buf[q] = in.snap[std::size_t(k) * kQ + q];
      fo = fo_buf;
    };
    if constexpr (!kAa) {
      for (int q = 0; q < kQ; ++q) fo_buf[q] = fin[q * fs + idx];
    } else {
      fo = nullptr;
      if (interface) from_snapshot();
    }
    auto own_at = [&](int o) {
      if constexpr (kMode == SweepMode::kLocal) return push_target(o, x, idx, pushrow);
      return std::size_t(o) * fs + idx;
    };
    auto own_f = [&](int o) {
      if constexpr (!kAa) return fo[o];
      return fo ? fo[o] : fin[own_at(o)];
    };
    auto used = [&](int o) {
      if constexpr (kMode == SweepMode::kLocal) fout[own_at(o)] = 0.0;
    };
    double dm = 0.0;
    bool gas_dir[kQ] = {};
    bool any_gas = false;
    for (int q = 0; q < kQ; ++q) {
      const int o = opposite(q);
      const int sx = tx[std::size_t(1 - kC[q][0]) * nx + x];
      if (sx < 0 || rowbase[q] == kNoRow) {
        f[q * step] = own_f(o);  // leaves towards the source cell, bounces back
        continue;
      }
      const std::size_t nb = rowbase[q] + std::size_t(sx);
      const Cell c = in.flag[nb];
      if (is_fluid(c)) {
        const double fq =
            kMode == SweepMode::kLocal ? fin[std::size_t(o) * fs + idx] : fin[q * fs + nb];
        f[q * step] = fq;
        if (interface) {
          const double ex = fq - own_f(o);
          dm += (c == Cell::kLiquid) ? ex : ex * 0.5 * (in.fill[idx] + in.fill[nb]);
        }
      } else if (c == Cell::kWall) {
        const Vec3 uw = in.wall_velocity[in.wall_tag[nb]];
        const double cu = kC[q][0] * uw.x + kC[q][1] * uw.y + kC[q][2] * uw.z;
        // rho_w approximated by 1: the correction is O(u_w Ma^2) smaller than the term.
        f[q * step] = own_f(o) + 6.0 * kW[q] * cu;
        used(o);
      } else if (c == Cell::kOutflow) {
        if (kAa && fo == nullptr) from_snapshot();
        const double out_q = own_f(o), back = own_f(q);
        f[q * step] = back;  // zero gradient
        const double w = interface ? in.fill[idx] : 1.0;
        outflow += w * (out_q - back);
        if (interface) dm += w * (back - out_q);
        used(o);
      } else if constexpr (kFs) {  // gas
        gas_dir[q] = true;
        any_gas = true;
      } else {
        f[q * step] = own_f(o);  // without free surface a gas cell acts as a wall
        used(o);
      }
    }
    if (kFs && any_gas) {
      // Gas side: f_q = feq_q(rho_G, u) + feq_opp(rho_G, u) - f_opp(x), u the cell's velocity.
      if (fo == nullptr) {
        // In place, a cell without snapshot: a liquid cell touching gas, which the in-place
        // sweep excludes (its neighbours may have overwritten these values): counted, and the
        // solver stops with an error.
        __atomic_fetch_add(&in.in_place_violations, std::uint64_t(1), __ATOMIC_RELAXED);
        for (int q = 0; q < kQ; ++q) fo_buf[q] = fin[own_at(q)];
        fo = fo_buf;
      }
      double r0, j0[3];
      moments(fo, r0, j0);
      const double u0[3] = {j0[0] / r0 - 0.5 * m.g[0], j0[1] / r0 - 0.5 * m.g[1],
                            j0[2] / r0 - 0.5 * m.g[2]};
      for (int q = 0; q < kQ; ++q) {
        if (!gas_dir[q]) continue;
        const int o = opposite(q);
        f[q * step] =
            equilibrium_q(q, m.gas_density, u0) + equilibrium_q(o, m.gas_density, u0) - fo[o];
        used(o);
      }
    }
    return dm;
  };
  // tgt (kPush only): where each post-collision value goes.
  // snap_k >= 0 (in place): the values are also kept for the next step's snapshot.
  auto keep = [&](std::int32_t snap_k, int q, double v) {
    if (kAa && snap_k >= 0) in.snap_next[std::size_t(snap_k) * kQ + q] = v;
  };
  auto collide_scalar = [&](std::size_t idx, const std::size_t* tgt, double* f, double dm,
                            bool interface, std::int32_t snap_k, std::uint64_t& n_low,
                            std::uint64_t& n_high) {
    const double rho = collide_cell<kGrains, kRheo, kTrt>(m, in, idx, f, n_low, n_high);
    for (int q = 0; q < kQ; ++q) {
      fout[kMode == SweepMode::kPush ? tgt[q] : q * fs + idx] = f[q];
      keep(snap_k, q, f[q]);
    }
    if (kFs) {
      in.rho_out[idx] = rho;
      in.mass[idx] = interface ? in.mass[idx] + dm : rho;
    }
  };
  // Collides the batch (unused lanes repeat lane 0 and are neither counted nor stored).
  auto flush = [&](Batch& b, std::uint64_t& n_low, std::uint64_t& n_high) {
    if (b.count == 0) return;
    for (int l = b.count; l < kLanes; ++l) {
      for (int q = 0; q < kQ; ++q) b.f[q][l] = b.f[q][0];
      b.slot[l] = -1;
    }
    simd::V f[kQ];
    for (int q = 0; q < kQ; ++q) f[q] = simd::load(b.f[q]);
    BlockGrains bg;
    if constexpr (kGrains) bg = {b.slot, in.slot_velocity, in.slot_force};
    const simd::V rho =
        simd::bulk_lanes<kTrt, kRheo, kGrains>(f, bp, bg, 0, b.count, n_low, n_high);
    for (int q = 0; q < kQ; ++q) simd::store(b.f[q], f[q]);
    for (int l = 0; l < b.count; ++l) {
      const std::size_t idx = b.idx[l];
      for (int q = 0; q < kQ; ++q) {
        fout[kMode == SweepMode::kPush ? b.out[q][l] : q * fs + idx] = b.f[q][l];
        keep(b.snap[l], q, b.f[q][l]);
      }
      if (kFs) {
        in.rho_out[idx] = rho[l];
        in.mass[idx] = b.interface[l] ? in.mass[idx] + b.dm[l] : rho[l];
      }
    }
    b.count = 0;
  };
  // Liquid flags standing for the rows beyond a closed face: their directions bounce back,
  // which the bulk path does too.
  const std::vector<Cell> liquid_row(std::size_t(nx), Cell::kLiquid);
  // Rows shorter than a vector keep their end cells on the one-by-one path.
  const bool x_closed = !g.periodic[0] && nx >= kLanes;
#pragma omp parallel reduction(+ : low, high) if (n >= kParallelMin)
  {
    std::vector<std::uint8_t> mask(std::size_t(nx) + 1, 0);  // per thread: bulk cells of a row
    Batch batch;
    // Dynamic: the fluid of a free-surface scene sits in a few layers (a dam break's column,
    // a channel's bottom), so equal shares of rows are unequal work (static: thread 0 got 2/3
    // of the dam break). Which thread updates a row changes no result (rows and batch lanes are
    // independent; the clamp counts are integer sums).
#pragma omp for collapse(2) schedule(dynamic, 16) nowait
    for (int z = 0; z < nz; ++z) {
      for (int y = 0; y < ny; ++y) {
        double outflow = 0.0;
        const std::size_t row = g.index(0, y, z);
        const Cell* self = in.flag + row;
        // Rows without liquid or interface cells (gas, walls: most of a debris-flow scene)
        // cost a word-wise pass over their flags; the others are visited over [xlo, xhi) only.
        int xlo, xhi;
        fluid_extent(self, nx, xlo, xhi);
        if (xlo == xhi) {
          if (in.row_outflow) in.row_outflow[std::size_t(y) + std::size_t(ny) * z] = 0.0;
          continue;
        }
        // Source rows of every direction: rowbase (kNoRow beyond a closed face) for the scalar
        // path; for the bulk path the offset of the pulled value of cell 0 (beyond a closed
        // face: the cell's own opposite direction, bounce-back) and the source row's flags.
        std::ptrdiff_t boff[kQ];
        double* dst[kQ];
        const Cell* frow[kQ];
        std::size_t rowbase[kQ], pushrow[kQ];
        for (int q = 0; q < kQ; ++q) {
          const int sy = ty[std::size_t(1 - kC[q][1]) * ny + y];
          const int sz = tz[std::size_t(1 - kC[q][2]) * nz + z];
          const bool open = sy >= 0 && sz >= 0;
          const std::size_t srow = open ? g.index(0, sy, sz) : 0;
          rowbase[q] = open ? srow : kNoRow;
          const int py = ty[std::size_t(1 + kC[q][1]) * ny + y];
          const int pz = tz[std::size_t(1 + kC[q][2]) * nz + z];
          pushrow[q] = py >= 0 && pz >= 0 ? g.index(0, py, pz) : kNoRow;
          const std::size_t own_q = q * fs + row;
          if constexpr (kMode == SweepMode::kLocal) {
            // Direction q arrived in slot opp(q) of the cell itself (also from beyond a face).
            boff[q] = std::ptrdiff_t(opposite(q) * fs + row);
            dst[q] = fout + own_q;
          } else {
            boff[q] = open ? std::ptrdiff_t(q * fs + srow) - kC[q][0]
                           : std::ptrdiff_t(opposite(q) * fs + row);
            // kPush: slot opp(q) of x + c_q (x + c_x stays in the row: no bulk end cells).
            dst[q] = kMode == SweepMode::kTwoArrays || pushrow[q] == kNoRow
                         ? fout + own_q
                         : fout + (opposite(q) * fs + pushrow[q] + kC[q][0]);
          }
          frow[q] = open ? in.flag + srow : liquid_row.data();
        }
        // A bulk cell is liquid and all its neighbours are liquid or interface (or beyond a
        // closed face): plain streaming, vectorized collision. With periodic x the end cells
        // (x = 0, nx - 1) pull across the row ends and are never bulk; with a closed x face they
        // are, their directions from beyond it bouncing back (blended into the end lane by
        // lanes()). The mask covers [m0, m1); bm[m1] = 0 ends every run.
        std::uint8_t* bm = mask.data();
        const int m0 = x_closed ? xlo : std::max(xlo, 1);
        const int m1 = x_closed ? xhi : std::max(std::min(xhi, nx - 1), m0);
        bm[0] = bm[m1] = 0;
        if (vector_ok) {
          const int v0 = std::max(m0, 1), v1 = std::max(std::min(m1, nx - 1), v0);
          bulk_mask(self, frow, v0, v1, bm);
          // The end cells of a closed x face (x_closed: nx >= kLanes >= 2).
          auto end_cell = [&](int x, int beyond) {
            bool ok = self[x] == Cell::kLiquid;
            for (int q = 1; q < kQ; ++q)
              if (kC[q][0] != beyond) ok = ok && is_fluid(frow[q][x - kC[q][0]]);
            bm[x] = std::uint8_t(ok);
          };
          if (m0 == 0 && m1 > 0) end_cell(0, 1);
          if (m1 == nx && m0 < nx) end_cell(nx - 1, -1);
        } else {
          std::fill(bm + m0, bm + m1, 0);
        }
        auto lanes = [&](int x, int from) DFB_LBM_INLINE {
          simd::V f[kQ];
          static_for<kQ>([&](auto q) DFB_LBM_INLINE {
            constexpr int Q = decltype(q)::value;
            // Under kPush a vector at a closed x face does not read the lane beyond it (a slot
            // of the neighbouring row's end cell, which that cell rewrites in the same sweep);
            // the lane is set below.
            if (kMode == SweepMode::kPush && kC[Q][0] == 1 && x == 0) {
              f[q] = simd::load_lanes(fin + boff[q] + x, 1, kLanes);
            } else if (kMode == SweepMode::kPush && kC[Q][0] == -1 && x + kLanes == nx) {
              f[q] = simd::load_lanes(fin + boff[q] + x, 0, kLanes - 1);
            } else {
              f[q] = simd::load(fin + boff[q] + x);
            }
            // The lines of the next row, for reading and for writing: rows are short (the
            // fluid part of a row is often a few vectors), so the hardware prefetcher never
            // ramps up on the 38 streams (measured +40 % on the dam break, docs/lbm.md).
            // (kLocal: the same 19 lines for reading and writing, prefetched once.)
            if constexpr (kMode != SweepMode::kLocal)
              __builtin_prefetch(fin + boff[q] + x + nx, 0, 3);
            __builtin_prefetch(dst[q] + x + nx, 1, 3);
          });
          // At a closed x face (only then can a vector start at 0 or end at nx): the
          // directions from beyond it bounce back, the cell's own opposite distribution.
          if (kMode != SweepMode::kLocal && x == 0) {  // (kLocal: already in place)
            static_for<kQ>([&](auto q) DFB_LBM_INLINE {
              constexpr int Q = decltype(q)::value;
              if constexpr (kC[Q][0] == 1) f[Q][0] = fin[opposite(Q) * fs + row];
            });
          }
          if (kMode != SweepMode::kLocal && x + kLanes == nx) {
            static_for<kQ>([&](auto q) DFB_LBM_INLINE {
              constexpr int Q = decltype(q)::value;
              if constexpr (kC[Q][0] == -1)
                f[Q][kLanes - 1] = fin[opposite(Q) * fs + row + std::size_t(nx - 1)];
            });
          }
          BlockGrains bg;
          std::int32_t slots[kLanes];
          if constexpr (kGrains) {
            bg = {in.grain_slot + row + x, in.slot_velocity, in.slot_force};
            if (kAa && from > 0) {  // the overlapped lanes are garbage in place: no forces
              for (int l = 0; l < kLanes; ++l) slots[l] = l < from ? -1 : bg.slot[l];
              bg.slot = slots;
            }
          }
          const simd::V rho =
              simd::bulk_lanes<kTrt, kRheo, kGrains>(f, bp, bg, from, kLanes, low, high);
          // In place the overlapped lanes (below `from`) recomputed cells whose slots were
          // already overwritten: only the others are stored.
          static_for<kQ>([&](auto q) DFB_LBM_INLINE {
            constexpr int Q = decltype(q)::value;
            int lo = kAa ? from : 0, hi = kLanes;
            if constexpr (kMode == SweepMode::kPush && kC[Q][0] != 0) {
              // At a closed x face the end lane's value for the face stays in the cell (slot Q),
              // where the second step reads it back as the bounced-back value.
              if (pushrow[Q] != kNoRow && kC[Q][0] == -1 && x == 0) {
                if (lo == 0) fout[Q * fs + row] = f[Q][0];
                lo = std::max(lo, 1);
              }
              if (pushrow[Q] != kNoRow && kC[Q][0] == 1 && x + kLanes == nx) {
                fout[Q * fs + row + std::size_t(nx - 1)] = f[Q][kLanes - 1];
                hi = kLanes - 1;
              }
            }
            if (lo > 0 || hi < kLanes) {
              simd::store_lanes(dst[Q] + x, f[Q], lo, hi);
            } else {
              simd::store(dst[Q] + x, f[Q]);
            }
          });
          if constexpr (kFs) {
            if (kAa && from > 0) {
              simd::store_lanes(in.rho_out + row + x, rho, from, kLanes);
              simd::store_lanes(in.mass + row + x, rho, from, kLanes);
            } else {
              simd::store(in.rho_out + row + x, rho);
              simd::store(in.mass + row + x, rho);
            }
          }
        };
        auto odd_cell = [&](int x) {
          const std::size_t idx = row + std::size_t(x);
          const bool interface = kFs && self[x] == Cell::kInterface;
          // As in lanes(), and the lines pull() reads besides the sources: the cell's own
          // distributions and, at interface cells, the fill levels of the 9 source rows.
          static_for<kQ>([&](auto q) DFB_LBM_INLINE {
            constexpr int Q = decltype(q)::value;
            __builtin_prefetch(fin + boff[Q] + x + nx, 0, 3);
            __builtin_prefetch(dst[Q] + x + nx, 1, 3);
            __builtin_prefetch(fin + Q * fs + idx + nx, 0, 3);
            if constexpr (kFs && kC[Q][0] == 0) {
              if (rowbase[Q] != kNoRow) __builtin_prefetch(in.fill + rowbase[Q] + x + nx, 0, 3);
            }
          });
          // In place, the snapshot index (looked up for interface cells, often missed).
          if constexpr (kAa) __builtin_prefetch(in.snap_of_cell + idx + nx, 0, 3);
          if (vector_ok) {
            const int l = batch.count;
            batch.idx[l] = idx;
            batch.interface[l] = interface;
            if constexpr (kGrains) batch.slot[l] = in.grain_slot[idx];
            if constexpr (kMode == SweepMode::kPush)
              for (int q = 0; q < kQ; ++q) batch.out[q][l] = push_target(q, x, idx, pushrow);
            batch.dm[l] = pull(x, idx, interface, rowbase, pushrow, &batch.f[0][l], kLanes, outflow,
                               batch.snap[l]);
            if (++batch.count == kLanes) flush(batch, low, high);
          } else {
            double f[kQ];
            std::size_t tgt[kQ];
            if constexpr (kMode == SweepMode::kPush)
              for (int q = 0; q < kQ; ++q) tgt[q] = push_target(q, x, idx, pushrow);
            std::int32_t snap_k;
            const double dm = pull(x, idx, interface, rowbase, pushrow, f, 1, outflow, snap_k);
            collide_scalar(idx, tgt, f, dm, interface, snap_k, low, high);
          }
        };
        for (int x = xlo; x < xhi;) {
          if (!bm[x]) {
            if (is_fluid(self[x])) odd_cell(x);
            ++x;
            continue;
          }
          int e = x + 1;
          while (bm[e]) ++e;     // bm[m1] == 0
          if (e - x < kLanes) {  // too short for a vector
            for (; x < e; ++x) odd_cell(x);
            continue;
          }
          for (; x + kLanes <= e; x += kLanes) lanes(x, 0);
          // The rest by one vector ending at e, overlapping the last: its overlapped lanes are
          // recomputed (two arrays: from the same inputs, same values; in place: from values
          // already overwritten, not stored) and not counted twice.
          if (x < e) lanes(e - kLanes, x - (e - kLanes));
          x = e;
        }
        if (in.row_outflow) in.row_outflow[std::size_t(y) + std::size_t(ny) * z] = outflow;
      }
    }
    flush(batch, low, high);
  }
  in.clamp_low = low;
  in.clamp_high = high;
}

template <bool kFs, bool kGrains, bool kRheo, bool kTrt>
void dispatch_mode(SweepInput& in) {
  switch (in.mode) {
    case SweepMode::kTwoArrays:
      return sweep_impl<SweepMode::kTwoArrays, kFs, kGrains, kRheo, kTrt>(in);
    case SweepMode::kPush:
      return sweep_impl<SweepMode::kPush, kFs, kGrains, kRheo, kTrt>(in);
    case SweepMode::kLocal:
      return sweep_impl<SweepMode::kLocal, kFs, kGrains, kRheo, kTrt>(in);
  }
}

template <bool kFs, bool kGrains, bool kRheo>
void dispatch_trt(SweepInput& in) {
  if (in.model->collision == Collision::kTrt) {
    dispatch_mode<kFs, kGrains, kRheo, true>(in);
  } else {
    dispatch_mode<kFs, kGrains, kRheo, false>(in);
  }
}

template <bool kFs, bool kGrains>
void dispatch_rheo(SweepInput& in, bool rheo) {
  rheo ? dispatch_trt<kFs, kGrains, true>(in) : dispatch_trt<kFs, kGrains, false>(in);
}

template <bool kFs>
void dispatch_grains(SweepInput& in, const SweepFeatures& ft) {
  ft.grains ? dispatch_rheo<kFs, true>(in, ft.rheology)
            : dispatch_rheo<kFs, false>(in, ft.rheology);
}

}  // namespace

void sweep_general(SweepInput& in, const SweepFeatures& features) {
  features.free_surface ? dispatch_grains<true>(in, features)
                        : dispatch_grains<false>(in, features);
}

}  // namespace dfb::lbm
