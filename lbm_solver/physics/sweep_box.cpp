#include "lbm_solver/physics/sweep_box.hpp"

#include <type_traits>

#include "lbm_solver/physics/simd.hpp"

namespace dfb::lbm {
namespace {

using simd::kLanes;
using simd::V;

// Distributions of more than this many bytes per buffer do not stay in cache between steps:
// then the stores bypass it (non-temporal). Below, a normal store keeps the next step's data in
// cache, which is faster for small grids.
inline constexpr std::size_t kStreamBytes = std::size_t(32) << 20;
// Out of cache, the hardware prefetchers do not keep up with 19 read streams: each chunk asks
// for the line of every direction this many cells ahead (measured best of 32, 48, 64, 96, 192
// cells on the 128^2 x 64 box: +25-30 % MLUPS; docs/lbm.md section 15).
inline constexpr int kPrefetch = 64;

// One row (y, z) of the box. Only x = 0 and x = nx - 1 pull across the periodic x ends: those
// two are gathered lane by lane into one vector, collided by the same code and written back
// lane by lane. Every other cell is in a whole-vector chunk whose sources stay in the row; the
// first and the last chunk (unaligned, normal stores) may overlap the aligned ones in between
// (streaming stores): an overlapped cell is computed twice from the same inputs, so it gets the
// same value, and no cell takes a slow path.
template <bool kTrt, bool kStream>
inline void sweep_row(const double* const* src, double* const* dst, int nx,
                      const simd::LaneParams& p) {
  auto staged = [&](const int* xs, int count) {
    V f[kQ];
    for (int q = 0; q < kQ; ++q) {
      alignas(64) double t[kLanes];
      // Unused lanes repeat a real cell, so they compute finite values that are dropped.
      for (int l = 0; l < kLanes; ++l) t[l] = src[q][wrap(xs[l < count ? l : 0] - kC[q][0], nx)];
      f[q] = simd::load(t);
    }
    simd::collide_lanes<kTrt>(f, p);
    for (int q = 0; q < kQ; ++q) {
      alignas(64) double t[kLanes];
      simd::store(t, f[q]);
      for (int l = 0; l < count; ++l) dst[q][xs[l]] = t[l];
    }
  };
  auto chunk = [&](int x, auto streaming) DFB_LBM_INLINE {
    V f[kQ];
    static_for<kQ>([&](auto q) DFB_LBM_INLINE { f[q] = simd::load(src[q] + x - kC[q][0]); });
    if constexpr (decltype(streaming)::value) {  // the large-grid case
      static_for<kQ>([&](auto q)
                         DFB_LBM_INLINE { __builtin_prefetch(src[q] + x + kPrefetch, 0, 3); });
    }
    simd::collide_lanes<kTrt>(f, p);
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      if constexpr (decltype(streaming)::value) {
        simd::stream(dst[q] + x, f[q]);
      } else {
        simd::store(dst[q] + x, f[q]);
      }
    });
  };
  if (nx < kLanes + 2) {  // short row: all staged
    int xs[kLanes];
    for (int x0 = 0; x0 < nx; x0 += kLanes) {
      const int count = nx - x0 < kLanes ? nx - x0 : kLanes;
      for (int l = 0; l < count; ++l) xs[l] = x0 + l;
      staged(xs, count);
    }
    return;
  }
  const int ends[2] = {0, nx - 1};
  staged(ends, nx > 1 ? 2 : 1);
  const int last = nx - 1 - kLanes;  // start of the last chunk
  int x = 1;
  if constexpr (kStream) {
    // Every direction shares the alignment of dst[0] (the caller checks).
    if (!simd::aligned(dst[0] + x)) chunk(x, std::false_type{});
    while (!simd::aligned(dst[0] + x)) ++x;
    for (; x <= last; x += kLanes) chunk(x, std::true_type{});
  } else {
    for (; x <= last; x += kLanes) chunk(x, std::false_type{});
  }
  if (x < nx - 1) chunk(last, std::false_type{});
}

template <bool kTrt, bool kStream>
void sweep_impl(const Grid& g, const simd::LaneParams& p, const double* fin, double* fout) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t n = g.cells(), fs = g.stride();
#pragma omp parallel if (n >= kParallelMin)
  {
#pragma omp for collapse(2) schedule(static)
    for (int z = 0; z < nz; ++z) {
      for (int y = 0; y < ny; ++y) {
        const double* src[kQ];
        double* dst[kQ];
        const std::size_t row = g.index(0, y, z);
        for (int q = 0; q < kQ; ++q) {
          const std::size_t srow = g.index(0, wrap(y - kC[q][1], ny), wrap(z - kC[q][2], nz));
          src[q] = fin + q * fs + srow;
          dst[q] = fout + q * fs + row;
        }
        sweep_row<kTrt, kStream>(src, dst, nx, p);
      }
    }
    if constexpr (kStream) simd::fence();  // before the implicit barrier: others read next step
  }
}

template <bool kTrt>
void sweep_choose(const Grid& g, const simd::LaneParams& p, const double* fin, double* fout) {
  const std::size_t fs = g.stride();
  // Streaming stores need every direction's rows equally aligned: the stride a multiple of the
  // width (Grid::stride() is).
  const bool stream = kQ * fs * sizeof(double) >= kStreamBytes && fs % kLanes == 0;
  stream ? sweep_impl<kTrt, true>(g, p, fin, fout) : sweep_impl<kTrt, false>(g, p, fin, fout);
}

}  // namespace

void sweep_box(const Grid& grid, const LatticeModel& model, const double* fin, double* fout) {
  const double omega = 1.0 / model.tau0;
  const bool trt = model.collision == Collision::kTrt;
  const simd::LaneParams p(model.g, omega, trt_omega_minus(omega, model.trt_magic), trt);
  trt ? sweep_choose<true>(grid, p, fin, fout) : sweep_choose<false>(grid, p, fin, fout);
}

}  // namespace dfb::lbm
