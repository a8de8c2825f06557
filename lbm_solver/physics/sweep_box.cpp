#include "lbm_solver/physics/sweep_box.hpp"

#include <algorithm>
#include <utility>

namespace dfb::lbm {
namespace {

struct Relaxation {
  double omega_p, omega_m, g[3];
};

// Compile-time loop: body(std::integral_constant<int, q>) for q = 0..N-1, as straight-line code
// (so that the x loop around it vectorizes; a runtime q loop gets vectorized as gathers instead).
template <int N, class F, int... Q>
inline void static_for_impl(F&& body, std::integer_sequence<int, Q...>) {
  (body(std::integral_constant<int, Q>{}), ...);
}
template <int N, class F>
inline void static_for(F&& body) {
  static_for_impl<N>(body, std::make_integer_sequence<int, N>{});
}

template <bool kTrt>
inline void collide_plain(double (&f)[kQ], const Relaxation& r) {
  double rho = 0, jx = 0, jy = 0, jz = 0;
  static_for<kQ>([&](auto q) {
    rho += f[q];
    if constexpr (kC[q][0] != 0) jx += kC[q][0] * f[q];
    if constexpr (kC[q][1] != 0) jy += kC[q][1] * f[q];
    if constexpr (kC[q][2] != 0) jz += kC[q][2] * f[q];
  });
  const double F[3] = {rho * r.g[0], rho * r.g[1], rho * r.g[2]};
  const double inv = 1.0 / rho;
  const double u[3] = {(jx + 0.5 * F[0]) * inv, (jy + 0.5 * F[1]) * inv, (jz + 0.5 * F[2]) * inv};
  const double usq = 1.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double uf = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
  if constexpr (kTrt) {
    double feq[kQ], s[kQ];
    static_for<kQ>([&](auto q) {
      const double cu = kC[q][0] * u[0] + kC[q][1] * u[1] + kC[q][2] * u[2];
      const double cf = kC[q][0] * F[0] + kC[q][1] * F[1] + kC[q][2] * F[2];
      feq[q] = kW[q] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - usq);
      s[q] = kW[q] * (3.0 * (cf - uf) + 9.0 * cu * cf);
    });
    relax_trt(f, feq, s, r.omega_p, r.omega_m);
  } else {
    const double a = 1.0 - 0.5 * r.omega_p;
    static_for<kQ>([&](auto q) {
      const double cu = kC[q][0] * u[0] + kC[q][1] * u[1] + kC[q][2] * u[2];
      const double cf = kC[q][0] * F[0] + kC[q][1] * F[1] + kC[q][2] * F[2];
      const double feq = kW[q] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - usq);
      const double s = kW[q] * (3.0 * (cf - uf) + 9.0 * cu * cf);
      f[q] += -r.omega_p * (f[q] - feq) + a * s;
    });
  }
}

// Vectorized update of cells x0 .. x0+len-1 of one row (len <= kBlock): each phase is a loop
// over x innermost, so every loop is a contiguous SIMD loop; the block lives in L1.
constexpr int kBlock = 32;

template <bool kTrt>
inline void collide_block(const double* const* src, double* const* dst, int x0, int len,
                          const Relaxation& r) {
  alignas(64) double f[kQ][kBlock];
  alignas(64) double rho[kBlock], ux[kBlock], uy[kBlock], uz[kBlock];
  static_for<kQ>([&](auto q) {
    const double* s = src[q] + x0 - kC[q][0];
#pragma omp simd
    for (int x = 0; x < len; ++x) f[q][x] = s[x];
  });
#pragma omp simd
  for (int x = 0; x < len; ++x) {
    double d = 0, jx = 0, jy = 0, jz = 0;
    static_for<kQ>([&](auto q) {
      d += f[q][x];
      if constexpr (kC[q][0] != 0) jx += kC[q][0] * f[q][x];
      if constexpr (kC[q][1] != 0) jy += kC[q][1] * f[q][x];
      if constexpr (kC[q][2] != 0) jz += kC[q][2] * f[q][x];
    });
    const double inv = 1.0 / d;
    rho[x] = d;
    ux[x] = (jx + 0.5 * d * r.g[0]) * inv;
    uy[x] = (jy + 0.5 * d * r.g[1]) * inv;
    uz[x] = (jz + 0.5 * d * r.g[2]) * inv;
  }
  if constexpr (kTrt) {
    for (int x = 0; x < len; ++x) {
      double c[kQ];
      for (int q = 0; q < kQ; ++q) c[q] = f[q][x];
      const double u[3] = {ux[x], uy[x], uz[x]};
      const double F[3] = {rho[x] * r.g[0], rho[x] * r.g[1], rho[x] * r.g[2]};
      double feq[kQ], s[kQ];
      equilibrium(rho[x], u, feq);
      guo_source(u, F, s);
      relax_trt(c, feq, s, r.omega_p, r.omega_m);
      for (int q = 0; q < kQ; ++q) dst[q][x0 + x] = c[q];
    }
  } else {
    const double a = 1.0 - 0.5 * r.omega_p, om = r.omega_p;
    static_for<kQ>([&](auto q) {
      double* out = dst[q] + x0;
#pragma omp simd
      for (int x = 0; x < len; ++x) {
        const double u0 = ux[x], u1 = uy[x], u2 = uz[x], d = rho[x];
        const double F0 = d * r.g[0], F1 = d * r.g[1], F2 = d * r.g[2];
        const double usq = 1.5 * (u0 * u0 + u1 * u1 + u2 * u2);
        const double uf = u0 * F0 + u1 * F1 + u2 * F2;
        const double cu = kC[q][0] * u0 + kC[q][1] * u1 + kC[q][2] * u2;
        const double cf = kC[q][0] * F0 + kC[q][1] * F1 + kC[q][2] * F2;
        const double feq = kW[q] * d * (1.0 + 3.0 * cu + 4.5 * cu * cu - usq);
        const double sq = kW[q] * (3.0 * (cf - uf) + 9.0 * cu * cf);
        out[x] = f[q][x] - om * (f[q][x] - feq) + a * sq;
      }
    });
  }
}

inline int wrap(int a, int n) {
  return a < 0 ? a + n : (a >= n ? a - n : a);
}

template <bool kTrt>
void sweep_impl(const Grid& g, const Relaxation& r, const double* fin, double* fout) {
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
      auto edge = [&](int x) {
        double f[kQ];
        for (int q = 0; q < kQ; ++q) f[q] = src[q][wrap(x - kC[q][0], nx)];
        collide_plain<kTrt>(f, r);
        for (int q = 0; q < kQ; ++q) dst[q][x] = f[q];
      };
      edge(0);
      if (nx > 1) edge(nx - 1);
      for (int x0 = 1; x0 < nx - 1; x0 += kBlock) {
        const int len = std::min(kBlock, nx - 1 - x0);
        collide_block<kTrt>(src, dst, x0, len, r);
      }
    }
  }
}

}  // namespace

void sweep_box(const Grid& grid, const LatticeModel& model, const double* fin, double* fout) {
  Relaxation r{1.0 / model.tau0, 0.0, {model.g[0], model.g[1], model.g[2]}};
  if (model.collision == Collision::kTrt) {
    r.omega_m = trt_omega_minus(r.omega_p, model.trt_magic);
    sweep_impl<true>(grid, r, fin, fout);
  } else {
    sweep_impl<false>(grid, r, fin, fout);
  }
}

}  // namespace dfb::lbm
