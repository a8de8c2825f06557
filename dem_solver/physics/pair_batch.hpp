#pragma once
// The grain-grain contact law for a batch of touching pairs at once, written as one loop of
// independent lanes over structure-of-arrays buffers so that the compiler vectorizes it (4 or
// 8 pairs per instruction; `#pragma omp simd`). It is the law of evaluate_contact
// (contact_impl.hpp) for what grain-grain pairs use: Hertz + viscoelastic normal force, the
// viscous tangential force capped by Coulomb, optional rolling resistance; the arms are the
// radii (contact point on each surface). Only the order of a few operations differs from the
// scalar law (round-off), and both the sweep and the cross-pair pass of world_forces.cpp use
// this one kernel, so a pair gives the same bits whichever pass evaluates it, on any thread
// count. Tested against evaluate_contact (tests/dem/test_pair_batch.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dem_solver/physics/params.hpp"
#include "dem_solver/physics/vec3.hpp"

namespace dfb::dem {

struct PairBatch {
  static constexpr int kMax = 32;  ///< lanes; a multiple of the widest vector (8 doubles)
  static constexpr int kPad = 8;   ///< lanes are evaluated in whole groups of kPad
  int m = 0;                       ///< lanes in use
  // Inputs per lane: d = x_i - x_j, its squared length, reach = r_i + r_j, the radii,
  // dv = v_i - v_j, the spins (r_eff and kappa follow from the radii, in the lanes).
  alignas(64) double dx[kMax], dy[kMax], dz[kMax], d2[kMax], reach[kMax];
  alignas(64) double ri[kMax], rj[kMax];
  alignas(64) double dvx[kMax], dvy[kMax], dvz[kMax];
  alignas(64) double wix[kMax], wiy[kMax], wiz[kMax], wjx[kMax], wjy[kMax], wjz[kMax];
  // Outputs: force on i (j gets minus it), torques on i and j.
  alignas(64) double fx[kMax], fy[kMax], fz[kMax];
  alignas(64) double tix[kMax], tiy[kMax], tiz[kMax], tjx[kMax], tjy[kMax], tjz[kMax];

  void set_geometry(int e, const Vec3& d, double dist2, double r_i, double r_j) {
    dx[e] = d.x;
    dy[e] = d.y;
    dz[e] = d.z;
    d2[e] = dist2;
    reach[e] = r_i + r_j;
    ri[e] = r_i;
    rj[e] = r_j;
  }
  void set_motion(int e, const Vec3& v_i, const Vec3& w_i, const Vec3& v_j, const Vec3& w_j) {
    const Vec3 dv = v_i - v_j;
    dvx[e] = dv.x;
    dvy[e] = dv.y;
    dvz[e] = dv.z;
    wix[e] = w_i.x;
    wiy[e] = w_i.y;
    wiz[e] = w_i.z;
    wjx[e] = w_j.x;
    wjy[e] = w_j.y;
    wjz[e] = w_j.z;
  }
  Vec3 force(int e) const { return {fx[e], fy[e], fz[e]}; }
  Vec3 torque_i(int e) const { return {tix[e], tiy[e], tiz[e]}; }
  Vec3 torque_j(int e) const { return {tjx[e], tjy[e], tjz[e]}; }

  /// Evaluates lanes [0, m) (and the padding up to the next multiple of kPad, filled with a
  /// harmless touching pair first). Every lane must be touching: 0 < d2 < reach^2.
  void evaluate(const ContactLaw& law) {
    const int mp = (m + kPad - 1) / kPad * kPad;
    for (int e = m; e < mp; ++e) {
      set_geometry(e, {1.0, 0.0, 0.0}, 1.0, 1.0, 1.0);
      set_motion(e, {}, {}, {}, {});
    }
    const double hf = law.hertz_factor, a = law.p.damping_a, eta = law.p.shear_damping;
    if (law.p.rolling_damping > 0.0 && law.p.rolling_friction > 0.0) {
      lanes<true>(mp, hf, a, eta, law.mu, law.p.rolling_damping, law.p.rolling_friction);
    } else {
      lanes<false>(mp, hf, a, eta, law.mu, 0.0, 0.0);
    }
  }

 private:
  template <bool kRolling>
  void lanes(int mp, double hf, double a, double eta, double mu, double eta_r, double mu_r) {
#pragma omp simd
    for (int e = 0; e < mp; ++e) {
      const double dist = std::sqrt(d2[e]);
      const double inv = 1.0 / dist;
      const double nx = dx[e] * inv, ny = dy[e] * inv, nz = dz[e] * inv;
      const double xi = reach[e] - dist, s = std::sqrt(xi);
      // Surface velocity of i relative to j at the contact point: dv + w_i x (-r_i n) -
      // w_j x (r_j n).
      const double r_i = ri[e], r_j = rj[e];
      const double reff = r_i * r_j / (r_i + r_j), kappa = hf * std::sqrt(reff);  // law.kappa
      const double vx =
          dvx[e] - r_i * (wiy[e] * nz - wiz[e] * ny) - r_j * (wjy[e] * nz - wjz[e] * ny);
      const double vy =
          dvy[e] - r_i * (wiz[e] * nx - wix[e] * nz) - r_j * (wjz[e] * nx - wjx[e] * nz);
      const double vz =
          dvz[e] - r_i * (wix[e] * ny - wiy[e] * nx) - r_j * (wjx[e] * ny - wjy[e] * nx);
      const double vn = vx * nx + vy * ny + vz * nz;
      const double fn = std::max(kappa * (xi * s - a * s * vn), 0.0);
      const double ux = vx - nx * vn, uy = vy - ny * vn, uz = vz - nz * vn;
      const double u = std::sqrt(ux * ux + uy * uy + uz * uz);
      const double ft = std::min(eta * u, mu * fn);
      const double scale = u > 0.0 ? -ft / (u > 0.0 ? u : 1.0) : 0.0;
      const double tx = ux * scale, ty = uy * scale, tz = uz * scale;
      fx[e] = nx * fn + tx;
      fy[e] = ny * fn + ty;
      fz[e] = nz * fn + tz;
      // (-r_i n) x ft and (r_j n) x (-ft): -r (n x ft).
      const double cx = ny * tz - nz * ty, cy = nz * tx - nx * tz, cz = nx * ty - ny * tx;
      double tix_ = -r_i * cx, tiy_ = -r_i * cy, tiz_ = -r_i * cz;
      double tjx_ = -r_j * cx, tjy_ = -r_j * cy, tjz_ = -r_j * cz;
      if constexpr (kRolling) {
        const double qx = wix[e] - wjx[e], qy = wiy[e] - wjy[e], qz = wiz[e] - wjz[e];
        const double qn = qx * nx + qy * ny + qz * nz;
        const double px = qx - nx * qn, py = qy - ny * qn, pz = qz - nz * qn;
        const double lw = std::sqrt(px * px + py * py + pz * pz);
        const double mr = std::min(eta_r * lw, mu_r * reff * fn);
        const double sr = lw > 0.0 ? -mr / (lw > 0.0 ? lw : 1.0) : 0.0;
        tix_ += px * sr;
        tiy_ += py * sr;
        tiz_ += pz * sr;
        tjx_ -= px * sr;
        tjy_ -= py * sr;
        tjz_ -= pz * sr;
      }
      tix[e] = tix_;
      tiy[e] = tiy_;
      tiz[e] = tiz_;
      tjx[e] = tjx_;
      tjy[e] = tjy_;
      tjz[e] = tjz_;
    }
  }
};

}  // namespace dfb::dem
