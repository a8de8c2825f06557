#pragma once
// Vectorized collision of a run of up to kBlock consecutive cells of one x-row whose
// distributions are pulled from plain neighbours (no wall, gas, outflow or grain involved).
// Every phase is a loop over x innermost, so each loop is a contiguous SIMD loop; the block
// rows stay in L1 between the phases. Used by sweep_box for all cells and by sweep_general for
// its bulk cells. Same formulas as lattice.hpp / rheology.hpp (Bingham only: Herschel-Bulkley
// cells take the scalar path).
//
// Pre:  src[q] + x - c_qx is the source of direction q for cell x of the run; dst[q] + x the
//       destination; sources and destinations do not overlap; rho_out/mass_out point at the
//       first cell of the run (or are null).

#include <cmath>
#include <cstdint>
#include <utility>

#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/model.hpp"

namespace dfb::lbm {

inline constexpr int kBlock = 32;

// Compile-time loop: body(std::integral_constant<int, q>) for q = 0..N-1 as straight-line code
// (a runtime q loop inside the x loop gets vectorized as gathers instead).
// Forced inlining keeps the fused loops straight-line; sanitizer builds skip it (compile time).
#ifdef DFB_LBM_NO_FORCE_INLINE
#define DFB_LBM_INLINE
#else
#define DFB_LBM_INLINE __attribute__((always_inline))
#endif

template <int N, class F, int... Q>
inline DFB_LBM_INLINE void static_for_impl(F&& body, std::integer_sequence<int, Q...>) {
  (body(std::integral_constant<int, Q>{}), ...);
}
template <int N, class F>
inline DFB_LBM_INLINE void static_for(F&& body) {
  static_for_impl<N>(body, std::make_integer_sequence<int, N>{});
}

// c_q . (a, b, c) with the zero components of c_q dropped at compile time (0.0 * v cannot be
// folded without -ffast-math).
template <int Q>
inline DFB_LBM_INLINE double cdot(double a, double b, double c) {
  double r = 0.0;
  if constexpr (kC[Q][0] != 0) r = kC[Q][0] > 0 ? a : -a;
  if constexpr (kC[Q][1] != 0)
    r = kC[Q][0] == 0 ? (kC[Q][1] > 0 ? b : -b) : (kC[Q][1] > 0 ? r + b : r - b);
  if constexpr (kC[Q][2] != 0)
    r = (kC[Q][0] == 0 && kC[Q][1] == 0) ? (kC[Q][2] > 0 ? c : -c) : (kC[Q][2] > 0 ? r + c : r - c);
  return r;
}

struct BlockParams {
  double g[3] = {0, 0, 0};
  double omega = 1.0;    // Newtonian 1/tau
  double omega_m = 1.0;  // Newtonian TRT antisymmetric rate
  double magic = 3.0 / 16.0;
  Rheology rheology;  // Bingham when kRheo
  double tau_min = 0.5, tau_max = 10.0;
  double grain_omega = 1.0;  // 1/grain_tau
};

// Immersed-grain data of a run (all null without grains): per cell its slot or -1, per slot the
// rigid-body velocity and the output force density p = rho (u_g - u_f) on the fluid.
struct BlockGrains {
  const std::int32_t* slot = nullptr;  // at the first cell of the run
  const Vec3* velocity = nullptr;
  Vec3* force = nullptr;
};

template <bool kTrt, bool kRheo, bool kGrains = false>
inline DFB_LBM_INLINE void collide_block(const double* const* src, double* const* dst, int x0,
                                         int len, const BlockParams& p, double* rho_out,
                                         double* mass_out, std::uint64_t& low, std::uint64_t& high,
                                         const BlockGrains& gr = {}) {
  // f[q][x]: the pulled distribution q of cell x0 + x, read in place (no copy: the rows are in
  // L1 after the first phase touches them).
  const double* f[kQ];
  for (int q = 0; q < kQ; ++q) f[q] = src[q] + x0 - kC[q][0];
  alignas(64) double rho[kBlock], ux[kBlock], uy[kBlock], uz[kBlock];
  alignas(64) double om[kBlock], omm[kBlock];
  alignas(64) double fx[kBlock], fy[kBlock], fz[kBlock];  // force density F
  alignas(64) double usq[kBlock], uf[kBlock];             // 3/2 u.u and u.F, per cell
  const double g0 = p.g[0], g1 = p.g[1], g2 = p.g[2];
#pragma omp simd
  for (int x = 0; x < len; ++x) {
    double d = 0, jx = 0, jy = 0, jz = 0;
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      d += f[q][x];
      if constexpr (kC[q][0] != 0) jx += kC[q][0] * f[q][x];
      if constexpr (kC[q][1] != 0) jy += kC[q][1] * f[q][x];
      if constexpr (kC[q][2] != 0) jz += kC[q][2] * f[q][x];
    });
    rho[x] = d;
    ux[x] = (jx + 0.5 * d * g0) / d;
    uy[x] = (jy + 0.5 * d * g1) / d;
    uz[x] = (jz + 0.5 * d * g2) / d;
    om[x] = p.omega;
    omm[x] = p.omega_m;
    fx[x] = d * g0;
    fy[x] = d * g1;
    fz[x] = d * g2;
  }
  if constexpr (kGrains) {
    // u above is the unforced velocity u_f; add p and shift u by p / (2 rho).
    for (int x = 0; x < len; ++x) {
      const std::int32_t sl = gr.slot[x];
      if (sl < 0) continue;
      const Vec3 ug = gr.velocity[sl];
      const Vec3 pf{rho[x] * (ug.x - ux[x]), rho[x] * (ug.y - uy[x]), rho[x] * (ug.z - uz[x])};
      gr.force[sl] = pf;
      fx[x] += pf.x;
      fy[x] += pf.y;
      fz[x] += pf.z;
      ux[x] += 0.5 * pf.x / rho[x];
      uy[x] += 0.5 * pf.y / rho[x];
      uz[x] += 0.5 * pf.z / rho[x];
      om[x] = p.grain_omega;
      omm[x] = 1.0 / (0.5 + p.magic / (1.0 / p.grain_omega - 0.5));
    }
  }
#pragma omp simd
  for (int x = 0; x < len; ++x) {
    usq[x] = 1.5 * (ux[x] * ux[x] + uy[x] * uy[x] + uz[x] * uz[x]);
    uf[x] = ux[x] * fx[x] + uy[x] * fy[x] + uz[x] * fz[x];
  }
  if constexpr (kRheo) {
    const Rheology& r = p.rheology;
    const double tau_cap = 0.5 + r.nu_max / kCs2, tau_pl = 0.5 + r.nu / kCs2;
    std::uint64_t lo = 0, hi = 0;
#pragma omp simd reduction(+ : lo, hi)
    for (int x = 0; x < len; ++x) {
      // Non-equilibrium flux accumulated in registers over all directions.
      const double d = rho[x], F0 = fx[x], F1 = fy[x], F2 = fz[x];
      const double u0 = ux[x], u1 = uy[x], u2 = uz[x], us = usq[x];
      double P0 = 0, P1 = 0, P2 = 0, P3 = 0, P4 = 0, P5 = 0;
      static_for<kQ>([&](auto q) DFB_LBM_INLINE {
        constexpr int Q = decltype(q)::value;
        if constexpr (Q != 0) {
          constexpr int cx = kC[Q][0], cy = kC[Q][1], cz = kC[Q][2];
          const double cu = cdot<Q>(u0, u1, u2);
          const double dq = f[Q][x] - kW[Q] * d * (1.0 + 3.0 * cu + 4.5 * cu * cu - us);
          if constexpr (cx != 0) P0 += dq;
          if constexpr (cy != 0) P1 += dq;
          if constexpr (cz != 0) P2 += dq;
          if constexpr (cx * cy == 1) P3 += dq;
          if constexpr (cx * cy == -1) P3 -= dq;
          if constexpr (cx * cz == 1) P4 += dq;
          if constexpr (cx * cz == -1) P4 -= dq;
          if constexpr (cy * cz == 1) P5 += dq;
          if constexpr (cy * cz == -1) P5 -= dq;
        }
      });
      const double pxx = P0 + u0 * F0, pyy = P1 + u1 * F1, pzz = P2 + u2 * F2;
      const double pxy = P3 + 0.5 * (u0 * F1 + u1 * F0);
      const double pxz = P4 + 0.5 * (u0 * F2 + u2 * F0);
      const double pyz = P5 + 0.5 * (u1 * F2 + u2 * F1);
      const double pp =
          pxx * pxx + pyy * pyy + pzz * pzz + 2.0 * (pxy * pxy + pxz * pxz + pyz * pyz);
      const double qm = std::sqrt(2.0 * pp) / (2.0 * d * kCs2);
      const double ys = r.sigma_y / d;
      const double gamma_c = ys / (r.nu_max - r.nu);
      const double gamma = qm <= tau_cap * gamma_c ? qm / tau_cap : (qm - ys / kCs2) / tau_pl;
      double tau = gamma > 0.0 ? qm / gamma : tau_cap;
      bool in_grain = false;  // grain cells keep grain_tau and are not counted
      if constexpr (kGrains) in_grain = gr.slot[x] >= 0;
      lo += !in_grain && tau < p.tau_min;
      hi += !in_grain && tau > p.tau_max;
      tau = tau < p.tau_min ? p.tau_min : (tau > p.tau_max ? p.tau_max : tau);
      om[x] = in_grain ? om[x] : 1.0 / tau;
      omm[x] = in_grain ? omm[x] : 1.0 / (0.5 + p.magic / (tau - 0.5));
    }
    low += lo;
    high += hi;
  }
  if constexpr (kTrt) {
    // One x loop with all direction pairs inside: the cell's moments stay in registers.
#pragma omp simd
    for (int x = 0; x < len; ++x) {
      const double u0 = ux[x], u1 = uy[x], u2 = uz[x], d = rho[x], wp = om[x], wm = omm[x];
      const double F0 = fx[x], F1 = fy[x], F2 = fz[x], us = usq[x], ufx = uf[x];
      const double ap = 1.0 - 0.5 * wp, am = 1.0 - 0.5 * wm;
      {
        const double e = kW[0] * d * (1.0 - us), s0 = kW[0] * (-3.0 * ufx);
        dst[0][x0 + x] = f[0][x] - wp * (f[0][x] - e) + ap * s0;
      }
      static_for<kQ / 2>([&](auto h) DFB_LBM_INLINE {
        constexpr int q = 2 * decltype(h)::value + 1, o = q + 1;
        // c_o = -c_q: feq and S split into even (+) and odd (-) parts in cu and cf.
        const double cu = cdot<q>(u0, u1, u2), cf = cdot<q>(F0, F1, F2);
        const double ep = kW[q] * d * (1.0 + 4.5 * cu * cu - us), em = kW[q] * d * 3.0 * cu;
        const double sp = kW[q] * (-3.0 * ufx + 9.0 * cu * cf), sm = kW[q] * 3.0 * cf;
        const double fq = f[q][x], fo = f[o][x];
        const double dp = -wp * (0.5 * (fq + fo) - ep) + ap * sp;
        const double dm = -wm * (0.5 * (fq - fo) - em) + am * sm;
        dst[q][x0 + x] = fq + dp + dm;
        dst[o][x0 + x] = fo + dp - dm;
      });
    }
  } else {
    // One x loop with all directions inside: the cell's moments stay in registers. Opposite
    // directions share their even and odd parts (c_o = -c_q), which halves the work.
#pragma omp simd
    for (int x = 0; x < len; ++x) {
      const double u0 = ux[x], u1 = uy[x], u2 = uz[x], d = rho[x], w = om[x];
      const double F0 = fx[x], F1 = fy[x], F2 = fz[x], us = usq[x], ufx = uf[x];
      const double a = 1.0 - 0.5 * w, keep = 1.0 - w;
      {
        const double e = kW[0] * d * (1.0 - us), s0 = kW[0] * (-3.0 * ufx);
        dst[0][x0 + x] = keep * f[0][x] + w * e + a * s0;
      }
      const double wd1 = kW[1] * d, wd7 = kW[7] * d;
      static_for<kQ / 2>([&](auto h) DFB_LBM_INLINE {
        constexpr int q = 2 * decltype(h)::value + 1, o = q + 1;
        const double wd = q < 7 ? wd1 : wd7;
        const double cu = cdot<q>(u0, u1, u2), cf = cdot<q>(F0, F1, F2);
        const double ep = wd * (1.0 + 4.5 * cu * cu - us), em = 3.0 * wd * cu;
        const double sp = kW[q] * (9.0 * cu * cf - 3.0 * ufx), sm = 3.0 * kW[q] * cf;
        const double cp = w * ep + a * sp, cm = w * em + a * sm;
        dst[q][x0 + x] = keep * f[q][x] + (cp + cm);
        dst[o][x0 + x] = keep * f[o][x] + (cp - cm);
      });
    }
  }
  if (rho_out) {
#pragma omp simd
    for (int x = 0; x < len; ++x) rho_out[x] = mass_out[x] = rho[x];
  }
}

}  // namespace dfb::lbm
