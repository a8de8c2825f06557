#include "lbm_solver/physics/sweep_box_aa.hpp"

#include "lbm_solver/physics/simd.hpp"

namespace dfb::lbm {
namespace {

using simd::kLanes;
using simd::V;

// Software prefetch distance [cells] (as sweep_box: the hardware prefetchers do not follow 19
// streams), with write intent: every line read is written back by the same cell update.
inline constexpr int kPrefetch = 64;

// Collides up to kLanes cells given by their slot addresses: in[q][l] is read, out[q][l]
// written (after all reads). Unused lanes repeat lane 0 and are dropped.
template <bool kTrt>
inline void staged(const std::size_t (*in)[kLanes], const std::size_t (*out)[kLanes], int count,
                   double* f, const simd::LaneParams& p) {
  V v[kQ];
  for (int q = 0; q < kQ; ++q) {
    alignas(64) double t[kLanes];
    for (int l = 0; l < kLanes; ++l) t[l] = f[in[q][l < count ? l : 0]];
    v[q] = simd::load(t);
  }
  simd::collide_lanes<kTrt>(v, p);
  for (int q = 0; q < kQ; ++q) {
    alignas(64) double t[kLanes];
    simd::store(t, v[q]);
    for (int l = 0; l < count; ++l) f[out[q][l]] = t[l];
  }
}

// Step 1 on row (y, z): pull f[q] from x - c_q, push the result to slot opp(q) at x + c_q.
// Whole vectors over x = 1 .. nx - 2 without overlap (an in-place sweep may not recompute a cell
// whose slots it already overwrote); the x ends (periodic wrap) and the remainder are staged.
template <bool kTrt>
void neighbours_row(const Grid& g, int y, int z, double* f, const simd::LaneParams& p) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t fs = g.stride();
  double* src[kQ];
  double* dst[kQ];
  for (int q = 0; q < kQ; ++q) {
    src[q] = f + q * fs + g.index(0, wrap(y - kC[q][1], ny), wrap(z - kC[q][2], nz));
    dst[q] = f + opposite(q) * fs + g.index(0, wrap(y + kC[q][1], ny), wrap(z + kC[q][2], nz));
  }
  int x = 1;
  if (nx >= kLanes + 2) {
    for (; x + kLanes <= nx - 1; x += kLanes) {
      V v[kQ];
      static_for<kQ>([&](auto q) DFB_LBM_INLINE { v[q] = simd::load(src[q] + x - kC[q][0]); });
      static_for<kQ>([&](auto q)
                         DFB_LBM_INLINE { __builtin_prefetch(src[q] + x + kPrefetch, 1, 3); });
      simd::collide_lanes<kTrt>(v, p);
      static_for<kQ>([&](auto q) DFB_LBM_INLINE { simd::store(dst[q] + x + kC[q][0], v[q]); });
    }
  }
  // Staged: x = 0, the remainder x .. nx - 2 and x = nx - 1 (each cell once).
  int xs[kLanes + 2];
  int m = 0;
  xs[m++] = 0;
  for (int r = x; r < nx - 1; ++r) xs[m++] = r;
  if (nx > 1) xs[m++] = nx - 1;
  for (int k0 = 0; k0 < m; k0 += kLanes) {
    const int count = m - k0 < kLanes ? m - k0 : kLanes;
    std::size_t in[kQ][kLanes], out[kQ][kLanes];
    for (int q = 0; q < kQ; ++q) {
      for (int l = 0; l < count; ++l) {
        const int xc = xs[k0 + l];
        in[q][l] = std::size_t(src[q] - f) + wrap(xc - kC[q][0], nx);
        out[q][l] = std::size_t(dst[q] - f) + wrap(xc + kC[q][0], nx);
      }
    }
    staged<kTrt>(in, out, count, f, p);
  }
}

// Step 2 on cells [b, e): read slot opp(q), write slot q of the same cell. b aligned to a vector
// of every direction (the stride is a multiple of kLanes), e - b a multiple of kLanes.
template <bool kTrt>
inline void local_range(std::size_t fs, std::size_t b, std::size_t e, double* f,
                        const simd::LaneParams& p) {
  for (std::size_t i = b; i < e; i += kLanes) {
    V v[kQ];
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      v[q] = simd::load(f + std::size_t(opposite(decltype(q)::value)) * fs + i);
    });
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      __builtin_prefetch(f + std::size_t(decltype(q)::value) * fs + i + kPrefetch, 1, 3);
    });
    simd::collide_lanes<kTrt>(v, p);
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      simd::store(f + std::size_t(decltype(q)::value) * fs + i, v[q]);
    });
  }
}

template <bool kTrt>
void local_staged(std::size_t fs, std::size_t b, std::size_t e, double* f,
                  const simd::LaneParams& p) {
  for (std::size_t i0 = b; i0 < e; i0 += kLanes) {
    const int count = e - i0 < std::size_t(kLanes) ? int(e - i0) : kLanes;
    std::size_t in[kQ][kLanes], out[kQ][kLanes];
    for (int q = 0; q < kQ; ++q) {
      for (int l = 0; l < count; ++l) {
        in[q][l] = opposite(q) * fs + i0 + l;
        out[q][l] = q * fs + i0 + l;
      }
    }
    staged<kTrt>(in, out, count, f, p);
  }
}

template <bool kTrt>
void pair_impl(const Grid& g, const simd::LaneParams& p, double* f) {
  const int ny = g.ny, nz = g.nz;
  const std::size_t n = g.cells(), fs = g.stride();
  // Vector part of step 2: from the first cell whose vectors are aligned, whole vectors.
  std::size_t head = 0;
  while (head < n && !simd::aligned(f + head)) ++head;
  const std::size_t vec = head + (n - head) / kLanes * kLanes;
  const std::int64_t chunks = std::int64_t((vec - head) / kLanes);
#pragma omp parallel if (n >= kParallelMin)
  {
#pragma omp for collapse(2) schedule(static)
    for (int z = 0; z < nz; ++z) {
      for (int y = 0; y < ny; ++y) neighbours_row<kTrt>(g, y, z, f, p);
    }
    // The implicit barrier above: step 1 is complete before any cell starts step 2.
#pragma omp for schedule(static) nowait
    for (std::int64_t c = 0; c < chunks; ++c) {
      const std::size_t b = head + std::size_t(c) * kLanes;
      local_range<kTrt>(fs, b, b + kLanes, f, p);
    }
#pragma omp single nowait
    {
      local_staged<kTrt>(fs, 0, head, f, p);
      local_staged<kTrt>(fs, vec, n, f, p);
    }
  }
}

}  // namespace

void sweep_box_aa_pair(const Grid& grid, const LatticeModel& model, double* f) {
  const double omega = 1.0 / model.tau0;
  const bool trt = model.collision == Collision::kTrt;
  const simd::LaneParams p(model.g, omega, trt_omega_minus(omega, model.trt_magic), trt);
  trt ? pair_impl<true>(grid, p, f) : pair_impl<false>(grid, p, f);
}

}  // namespace dfb::lbm
