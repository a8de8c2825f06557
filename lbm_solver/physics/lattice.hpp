#pragma once
// D3Q19 lattice constants and the per-cell algebra shared by every kernel: moments, equilibrium,
// Guo forcing, BGK/TRT relaxation and the non-equilibrium momentum flux. All in lattice units
// (dx = dt = 1, c_s^2 = 1/3). Functions are pure and inline so the kernels can fuse them.

#include <array>
#include <cstdint>

namespace dfb::lbm {

inline constexpr int kQ = 19;
inline constexpr double kCs2 = 1.0 / 3.0;

// Velocity set. Direction 0 is rest; opposite pairs are (1,2), (3,4), ..., (17,18).
inline constexpr std::array<std::array<int, 3>, kQ> kC = {{{0, 0, 0},
                                                           {1, 0, 0},
                                                           {-1, 0, 0},
                                                           {0, 1, 0},
                                                           {0, -1, 0},
                                                           {0, 0, 1},
                                                           {0, 0, -1},
                                                           {1, 1, 0},
                                                           {-1, -1, 0},
                                                           {1, -1, 0},
                                                           {-1, 1, 0},
                                                           {1, 0, 1},
                                                           {-1, 0, -1},
                                                           {1, 0, -1},
                                                           {-1, 0, 1},
                                                           {0, 1, 1},
                                                           {0, -1, -1},
                                                           {0, 1, -1},
                                                           {0, -1, 1}}};

inline constexpr std::array<double, kQ> kW = {
    1.0 / 3.0,  1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0,
    1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0,
    1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0};

/// Periodic index: a in [-n, 2n) mapped into [0, n) (a neighbour across a periodic face).
constexpr int wrap(int a, int n) {
  return a < 0 ? a + n : (a >= n ? a - n : a);
}

constexpr int opposite(int q) {
  return q == 0 ? 0 : (q % 2 == 1 ? q + 1 : q - 1);
}

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// Density and momentum sum_i f_i c_i of one cell.
inline void moments(const double* f, double& rho, double j[3]) {
  rho = 0;
  j[0] = j[1] = j[2] = 0;
  for (int q = 0; q < kQ; ++q) {
    rho += f[q];
    j[0] += f[q] * kC[q][0];
    j[1] += f[q] * kC[q][1];
    j[2] += f[q] * kC[q][2];
  }
}

// Second-order equilibrium f_i^eq(rho, u).
inline void equilibrium(double rho, const double u[3], double* feq) {
  const double usq = 1.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int q = 0; q < kQ; ++q) {
    const double cu = 3.0 * (kC[q][0] * u[0] + kC[q][1] * u[1] + kC[q][2] * u[2]);
    feq[q] = kW[q] * rho * (1.0 + cu + 0.5 * cu * cu - usq);
  }
}

inline double equilibrium_q(int q, double rho, const double u[3]) {
  const double usq = 1.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double cu = 3.0 * (kC[q][0] * u[0] + kC[q][1] * u[1] + kC[q][2] * u[2]);
  return kW[q] * rho * (1.0 + cu + 0.5 * cu * cu - usq);
}

// Guo et al. (2002) source S_i = w_i [3 (c_i - u) + 9 (c_i . u) c_i] . F, without the
// (1 - omega/2) prefactor, which depends on the relaxation and is applied in relax_*.
inline void guo_source(const double u[3], const double F[3], double* s) {
  const double uf = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
  for (int q = 0; q < kQ; ++q) {
    const double cf = kC[q][0] * F[0] + kC[q][1] * F[1] + kC[q][2] * F[2];
    const double cu = kC[q][0] * u[0] + kC[q][1] * u[1] + kC[q][2] * u[2];
    s[q] = kW[q] * (3.0 * (cf - uf) + 9.0 * cu * cf);
  }
}

// BGK: f <- f - omega (f - feq) + (1 - omega/2) S.
inline void relax_bgk(double* f, const double* feq, const double* s, double omega) {
  const double a = 1.0 - 0.5 * omega;
  for (int q = 0; q < kQ; ++q) f[q] += -omega * (f[q] - feq[q]) + a * s[q];
}

// TRT: symmetric part relaxed with omega_p (sets the viscosity), antisymmetric with omega_m.
inline void relax_trt(double* f, const double* feq, const double* s, double omega_p,
                      double omega_m) {
  const double ap = 1.0 - 0.5 * omega_p, am = 1.0 - 0.5 * omega_m;
  double out[kQ];
  out[0] = f[0] - omega_p * (f[0] - feq[0]) + ap * s[0];
  for (int q = 1; q < kQ; q += 2) {
    const int o = q + 1;
    const double fp = 0.5 * (f[q] + f[o]), fm = 0.5 * (f[q] - f[o]);
    const double ep = 0.5 * (feq[q] + feq[o]), em = 0.5 * (feq[q] - feq[o]);
    const double sp = 0.5 * (s[q] + s[o]), sm = 0.5 * (s[q] - s[o]);
    const double dp = -omega_p * (fp - ep) + ap * sp, dm = -omega_m * (fm - em) + am * sm;
    out[q] = f[q] + dp + dm;
    out[o] = f[o] + dp - dm;
  }
  for (int q = 0; q < kQ; ++q) f[q] = out[q];
}

// TRT antisymmetric rate from the "magic" parameter Lambda = (tau+ - 1/2)(tau- - 1/2).
inline double trt_omega_minus(double omega_p, double magic) {
  const double tp = 1.0 / omega_p - 0.5;
  return 1.0 / (0.5 + magic / tp);
}

// Non-equilibrium momentum flux Pi^neq_ab = sum_i c_ia c_ib (f_i - feq_i), corrected for the
// Guo forcing: returns Pi^neq + (u F + F u)/2, which equals -2 rho c_s^2 tau S (S the strain rate).
// Order: xx, yy, zz, xy, xz, yz.
inline std::array<double, 6> strain_flux(const double* f, const double* feq, const double u[3],
                                         const double F[3]) {
  std::array<double, 6> p{};
  for (int q = 1; q < kQ; ++q) {
    const double d = f[q] - feq[q];
    const int cx = kC[q][0], cy = kC[q][1], cz = kC[q][2];
    p[0] += cx * cx * d;
    p[1] += cy * cy * d;
    p[2] += cz * cz * d;
    p[3] += cx * cy * d;
    p[4] += cx * cz * d;
    p[5] += cy * cz * d;
  }
  p[0] += u[0] * F[0];
  p[1] += u[1] * F[1];
  p[2] += u[2] * F[2];
  p[3] += 0.5 * (u[0] * F[1] + u[1] * F[0]);
  p[4] += 0.5 * (u[0] * F[2] + u[2] * F[0]);
  p[5] += 0.5 * (u[1] * F[2] + u[2] * F[1]);
  return p;
}

}  // namespace dfb::lbm
