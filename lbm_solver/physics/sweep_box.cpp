#include "lbm_solver/physics/sweep_box.hpp"

#include <algorithm>

#include "lbm_solver/physics/collide_block.hpp"

namespace dfb::lbm {
namespace {

inline int wrap(int a, int n) {
  return a < 0 ? a + n : (a >= n ? a - n : a);
}

// Scalar update of a row-end cell, where x wraps. Kept out of line and unvectorized: vectorized
// across q it becomes a slow gather.
template <bool kTrt>
__attribute__((noinline, optimize("no-tree-vectorize"))) void edge_cell(const double* const* src,
                                                                        double* const* dst, int x,
                                                                        int nx,
                                                                        const BlockParams& p) {
  double f[kQ];
  for (int q = 0; q < kQ; ++q) f[q] = src[q][wrap(x - kC[q][0], nx)];
  double rho, j[3];
  moments(f, rho, j);
  const double F[3] = {rho * p.g[0], rho * p.g[1], rho * p.g[2]};
  const double u[3] = {(j[0] + 0.5 * F[0]) / rho, (j[1] + 0.5 * F[1]) / rho,
                       (j[2] + 0.5 * F[2]) / rho};
  double feq[kQ], s[kQ];
  equilibrium(rho, u, feq);
  guo_source(u, F, s);
  if constexpr (kTrt) {
    relax_trt(f, feq, s, p.omega, p.omega_m);
  } else {
    relax_bgk(f, feq, s, p.omega);
  }
  for (int q = 0; q < kQ; ++q) dst[q][x] = f[q];
}

template <bool kTrt>
void sweep_impl(const Grid& g, const BlockParams& p, const double* fin, double* fout) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t n = g.cells();
#pragma omp parallel for collapse(2) schedule(static) if (n >= kParallelMin)
  for (int z = 0; z < nz; ++z) {
    for (int y = 0; y < ny; ++y) {
      const double* src[kQ];
      double* dst[kQ];
      const std::size_t row = g.index(0, y, z);
      for (int q = 0; q < kQ; ++q) {
        const std::size_t srow = g.index(0, wrap(y - kC[q][1], ny), wrap(z - kC[q][2], nz));
        src[q] = fin + q * n + srow;
        dst[q] = fout + q * n + row;
      }
      edge_cell<kTrt>(src, dst, 0, nx, p);
      if (nx > 1) edge_cell<kTrt>(src, dst, nx - 1, nx, p);
      std::uint64_t lo = 0, hi = 0;
      for (int x0 = 1; x0 < nx - 1; x0 += kBlock) {
        const int len = std::min(kBlock, nx - 1 - x0);
        collide_block<kTrt, false>(src, dst, x0, len, p, nullptr, nullptr, lo, hi);
      }
    }
  }
}

}  // namespace

void sweep_box(const Grid& grid, const LatticeModel& model, const double* fin, double* fout) {
  BlockParams p;
  for (int a = 0; a < 3; ++a) p.g[a] = model.g[a];
  p.omega = 1.0 / model.tau0;
  if (model.collision == Collision::kTrt) {
    p.omega_m = trt_omega_minus(p.omega, model.trt_magic);
    sweep_impl<true>(grid, p, fin, fout);
  } else {
    sweep_impl<false>(grid, p, fin, fout);
  }
}

}  // namespace dfb::lbm
