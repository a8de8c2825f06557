#pragma once
// Vectorized collision of kLanes bulk cells of sweep_general (liquid cells whose distributions
// are all pulled from liquid or interface cells, or bounced back from a closed grid face):
// gravity, immersed-grain forcing, Bingham rheology (regularized, explicit) and BGK or TRT, with
// per-lane relaxation rates. Same formulas as lattice.hpp / rheology.hpp with the algebra of
// simd::collide_lanes; the reference twin (reference.cpp) checks both to 1e-13.
//
// Pre:  f[q] holds the pulled distributions of the kLanes cells; gr.slot (grains only) points
//       at the slot of the first lane. Only lanes [from, to) are counted in low/high (lanes below
//       `from` were already updated by an overlapping call and are recomputed identically; lanes
//       from `to` on are padding).
// Post: f holds the post-collision distributions; returns the densities; gr.force[slot] holds
//       the IBM force density of every grain lane.

#include <cstdint>

#include "lbm_solver/physics/collide_block.hpp"
#include "lbm_solver/physics/simd.hpp"

namespace dfb::lbm::simd {

template <bool kTrt, bool kRheo, bool kGrains>
inline DFB_LBM_INLINE V bulk_lanes(V* f, const BlockParams& p, const BlockGrains& gr, int from,
                                   int to, std::uint64_t& low, std::uint64_t& high) {
  V rho, jx, jy, jz;
  moments_lanes(f, rho, jx, jy, jz);
  const V inv = 1.0 / rho;
  // Unforced velocity u_f = (j + rho g / 2) / rho and force density F = rho g.
  V u0 = jx * inv + 0.5 * p.g[0], u1 = jy * inv + 0.5 * p.g[1], u2 = jz * inv + 0.5 * p.g[2];
  V F0 = rho * p.g[0], F1 = rho * p.g[1], F2 = rho * p.g[2];
  V wp = V{} + p.omega, wm = V{} + (kTrt ? p.omega_m : p.omega);
  bool grain[kLanes] = {};
  if constexpr (kGrains) {
    bool any = false;
    for (int l = 0; l < kLanes; ++l) any |= (grain[l] = gr.slot[l] >= 0);
    if (any) {
      // p = rho (u_g - u_f) relaxes the fluid to the grain (docs/lbm.md section 6); the
      // velocity is shifted by p / (2 rho), the lane relaxes at the grain rate. Vectorized with
      // zero p on the other lanes.
      const double gm = kTrt ? 1.0 / (0.5 + p.magic / (1.0 / p.grain_omega - 0.5)) : p.grain_omega;
      V gx = V{} + 0.0, gy = gx, gz = gx, on = gx;
      for (int l = 0; l < kLanes; ++l) {
        if (!grain[l]) continue;
        const Vec3 ug = gr.velocity[gr.slot[l]];
        gx[l] = ug.x;
        gy[l] = ug.y;
        gz[l] = ug.z;
        on[l] = 1.0;
        wp[l] = p.grain_omega;
        wm[l] = gm;
      }
      const V px = on * (rho * (gx - u0)), py = on * (rho * (gy - u1)), pz = on * (rho * (gz - u2));
      for (int l = 0; l < kLanes; ++l)
        if (grain[l]) gr.force[gr.slot[l]] = Vec3{px[l], py[l], pz[l]};
      F0 += px;
      F1 += py;
      F2 += pz;
      const V h = 0.5 * inv;
      u0 += px * h;
      u1 += py * h;
      u2 += pz * h;
    }
  }
  const V us = 1.5 * (u0 * u0 + u1 * u1 + u2 * u2);
  if constexpr (kRheo) {
    // Non-equilibrium flux corrected for the forcing, P = -2 rho c_s^2 tau S (rheology.hpp).
    V P0 = V{} + 0.0, P1 = P0, P2 = P0, P3 = P0, P4 = P0, P5 = P0;
    static_for<kQ>([&](auto q) DFB_LBM_INLINE {
      constexpr int Q = decltype(q)::value;
      if constexpr (Q != 0) {
        constexpr int cx = kC[Q][0], cy = kC[Q][1], cz = kC[Q][2];
        const V cu = cdot_v<Q>(u0, u1, u2);
        const V dq = f[Q] - (kW[Q] * rho) * (1.0 + 3.0 * cu + 4.5 * cu * cu - us);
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
    const V pxx = P0 + u0 * F0, pyy = P1 + u1 * F1, pzz = P2 + u2 * F2;
    const V pxy = P3 + 0.5 * (u0 * F1 + u1 * F0);
    const V pxz = P4 + 0.5 * (u0 * F2 + u2 * F0);
    const V pyz = P5 + 0.5 * (u1 * F2 + u2 * F1);
    const V pp = pxx * pxx + pyy * pyy + pzz * pzz + 2.0 * (pxy * pxy + pxz * pxz + pyz * pyz);
    // Divisions by constants are multiplications by their reciprocals: a vector division
    // costs about ten multiplications.
    const V qm = simd::sqrt(2.0 * pp) * (inv * (0.5 / kCs2));
    const Rheology& r = p.rheology;
    const double tau_cap = 0.5 + r.nu_max / kCs2, tau_pl = 0.5 + r.nu / kCs2;
    const V ys = r.sigma_y * inv;
    const V gamma_c = ys * (1.0 / (r.nu_max - r.nu));
    const V gamma =
        qm <= tau_cap * gamma_c ? qm * (1.0 / tau_cap) : (qm - ys * (1.0 / kCs2)) * (1.0 / tau_pl);
    V tau = gamma > 0.0 ? qm / gamma : V{} + tau_cap;
    for (int l = from; l < to; ++l) {  // grain lanes keep grain_tau and are not counted
      low += !grain[l] && tau[l] < p.tau_min;
      high += !grain[l] && tau[l] > p.tau_max;
    }
    tau = tau < p.tau_min ? V{} + p.tau_min : (tau > p.tau_max ? V{} + p.tau_max : tau);
    // omega- = 1 / (1/2 + Lambda / (tau - 1/2)) with one division.
    const V rp = 1.0 / tau, rm = (tau - 0.5) / (0.5 * (tau - 0.5) + p.magic);
    for (int l = 0; l < kLanes; ++l) {
      wp[l] = grain[l] ? wp[l] : rp[l];
      if constexpr (kTrt) wm[l] = grain[l] ? wm[l] : rm[l];
    }
    if constexpr (!kTrt) wm = wp;
  }
  // Collision with F general (see simd::collide_lanes for the algebra):
  //   even_q = w_q [A + cu (B cu + C cf)],  odd_q = w_q [D cu + E cf],  cf = c_q . F.
  const V uf = u0 * F0 + u1 * F1 + u2 * F2;
  const V ap = 1.0 - 0.5 * wp, am = 1.0 - 0.5 * wm;
  const V A = rho * wp * (1.0 - us) - 3.0 * ap * uf;
  const V B = 4.5 * rho * wp, C = 9.0 * ap, D = 3.0 * rho * wm, E = 3.0 * am;
  const V keep = 1.0 - wp, hp = 0.5 * wp, hm = 0.5 * wm;
  f[0] = keep * f[0] + kW[0] * A;
  static_for<kQ / 2>([&](auto h) DFB_LBM_INLINE {
    constexpr int q = 2 * decltype(h)::value + 1, o = q + 1;
    const V cu = cdot_v<q>(u0, u1, u2), cf = cdot_v<q>(F0, F1, F2);
    const V even = kW[q] * (A + cu * (B * cu + C * cf));
    const V odd = kW[q] * (D * cu + E * cf);
    const V fq = f[q], fo = f[o];
    if constexpr (kTrt) {
      const V dp = even - hp * (fq + fo), dm = odd - hm * (fq - fo);
      f[q] = fq + dp + dm;
      f[o] = fo + dp - dm;
    } else {
      f[q] = keep * fq + (even + odd);
      f[o] = keep * fo + (even - odd);
    }
  });
  return rho;
}

}  // namespace dfb::lbm::simd
