#pragma once
// Fixed-width double vectors (GCC vector extensions) for the LBM kernels, and the fused
// register kernel that collides kLanes cells at once. The width follows the target: 8 lanes
// with AVX-512 (the release build uses -march=native), 4 with AVX, 2 otherwise, so the same
// source compiles for valgrind (AVX2) and sanitizer (SSE2) builds. Explicit vectors instead of
// `omp simd` loops: the compiler no longer decides per loop whether (and how) to vectorize, the
// 19 distributions of a cell stay in registers from load to store, and no remainder loop runs
// scalar.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "lbm_solver/physics/collide_block.hpp"
#include "lbm_solver/physics/lattice.hpp"

namespace dfb::lbm::simd {

#if defined(__AVX512F__)
inline constexpr int kLanes = 8;
#elif defined(__AVX__)
inline constexpr int kLanes = 4;
#else
inline constexpr int kLanes = 2;
#endif
typedef double V __attribute__((vector_size(kLanes * sizeof(double))));

// Unaligned load and store (memcpy compiles to one vector move).
inline DFB_LBM_INLINE V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline DFB_LBM_INLINE void store(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}
// Loads lanes [from, to) from p[from, to) and zeroes the others (which are not read).
inline DFB_LBM_INLINE V load_lanes(const double* p, int from, int to) {
#if defined(__AVX512F__)
  const unsigned m = (0xFFu << from) & (0xFFu >> (8 - to));
  return reinterpret_cast<V>(_mm512_maskz_loadu_pd(__mmask8(m), p));
#else
  V v = V{} + 0.0;
  for (int l = from; l < to; ++l) v[l] = p[l];
  return v;
#endif
}
// Stores lanes [from, to) of v to p[from, to) and leaves the others untouched.
inline DFB_LBM_INLINE void store_lanes(double* p, V v, int from, int to) {
#if defined(__AVX512F__)
  const unsigned m = (0xFFu << from) & (0xFFu >> (8 - to));
  _mm512_mask_storeu_pd(p, __mmask8(m), reinterpret_cast<__m512d>(v));
#else
  for (int l = from; l < to; ++l) p[l] = v[l];
#endif
}
// Non-temporal store (p aligned to sizeof(V)): the line is written without being read first,
// which saves the write-allocate traffic (a third of the bytes of a pull step out of cache).
// Call fence() before other threads read what was stored.
inline DFB_LBM_INLINE void stream(double* p, V v) {
#if defined(__AVX512F__)
  _mm512_stream_pd(p, reinterpret_cast<__m512d>(v));
#elif defined(__AVX__)
  _mm256_stream_pd(p, reinterpret_cast<__m256d>(v));
#else
  store(p, v);
#endif
}
inline void fence() {
#if defined(__AVX__)
  _mm_sfence();
#endif
}
inline DFB_LBM_INLINE V sqrt(V v) {
#if defined(__AVX512F__) && !defined(__clang__)
  // The masked builtin with v as pass-through: _mm512_sqrt_pd's undefined pass-through value
  // trips -Wmaybe-uninitialized in g++ 12.
  return __builtin_ia32_sqrtpd512_mask(v, v, -1, _MM_FROUND_CUR_DIRECTION);
#elif defined(__AVX512F__)
  return reinterpret_cast<V>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(v)));
#elif defined(__AVX__)
  return reinterpret_cast<V>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
#else
  for (int l = 0; l < kLanes; ++l) v[l] = std::sqrt(v[l]);
  return v;
#endif
}
inline bool aligned(const double* p) {
  return reinterpret_cast<std::uintptr_t>(p) % sizeof(V) == 0;
}

// c_q . (a, b, c) with the zero components of c_q dropped at compile time.
template <int Q>
inline DFB_LBM_INLINE V cdot_v(V a, V b, V c) {
  constexpr int cx = kC[Q][0], cy = kC[Q][1], cz = kC[Q][2];
  const V x = cx > 0 ? a : -a, y = cy > 0 ? b : -b, z = cz > 0 ? c : -c;
  if constexpr (cx != 0 && cy != 0) return x + y;
  if constexpr (cx != 0 && cz != 0) return x + z;
  if constexpr (cy != 0 && cz != 0) return y + z;
  if constexpr (cx != 0) return x;
  if constexpr (cy != 0) return y;
  return z;
}

// Per-sweep constants of a Newtonian collision with constant gravity g (lattice units).
// BGK uses wp only (wm = wp). kp/km fold the Guo source of each direction pair into the
// equilibrium polynomial (see collide_lanes).
struct LaneParams {
  double g[3] = {0, 0, 0};
  double wp = 1, wm = 1;  // omega (BGK), omega+ and omega- (TRT)
  double kp[kQ] = {}, km[kQ] = {};

  LaneParams(const double grav[3], double omega_p, double omega_m, bool trt) {
    for (int a = 0; a < 3; ++a) g[a] = grav[a];
    wp = omega_p;
    wm = trt ? omega_m : omega_p;
    const double ap = 1.0 - 0.5 * wp, am = 1.0 - 0.5 * wm;
    for (int q = 0; q < kQ; ++q) {
      const double cg = kC[q][0] * g[0] + kC[q][1] * g[1] + kC[q][2] * g[2];
      kp[q] = 9.0 * ap * cg;
      km[q] = 3.0 * am * cg;
    }
  }
};

// Density and momentum of kLanes cells, summed in direction order (the same order in every
// kernel, so the kernels agree bit for bit where they should).
inline DFB_LBM_INLINE void moments_lanes(const V* f, V& rho, V& jx, V& jy, V& jz) {
  rho = f[0];
  jx = jy = jz = V{} + 0.0;
  static_for<kQ>([&](auto q) DFB_LBM_INLINE {
    constexpr int Q = decltype(q)::value;
    if constexpr (Q != 0) {
      rho += f[Q];
      if constexpr (kC[Q][0] > 0) jx += f[Q];
      if constexpr (kC[Q][0] < 0) jx -= f[Q];
      if constexpr (kC[Q][1] > 0) jy += f[Q];
      if constexpr (kC[Q][1] < 0) jy -= f[Q];
      if constexpr (kC[Q][2] > 0) jz += f[Q];
      if constexpr (kC[Q][2] < 0) jz -= f[Q];
    }
  });
}

// Collides kLanes cells whose pulled distributions are f[0..kQ-1] (one vector per direction),
// in place. Same physics as lattice.hpp (BGK or TRT with Guo forcing F = rho g), with the
// algebra rearranged so that each direction pair costs a few FMAs:
//   omega f^eq_q + (1 - omega/2) S_q = rho w_q [A + c.u (4.5 omega c.u + 9 a c.g)] (even part)
//                                      + rho w_q [3 omega c.u + 3 a c.g]           (odd part)
// with A = omega (1 - 1.5 u.u) - 3 a u.g, a = 1 - omega/2 (TRT: omega+/- for the two parts).
// Results agree with the reference twin to a few ulps (KernelsAgree.*).
template <bool kTrt>
inline DFB_LBM_INLINE void collide_lanes(V* f, const LaneParams& p) {
  V rho, jx, jy, jz;
  moments_lanes(f, rho, jx, jy, jz);
  const V inv = 1.0 / rho;
  const V u0 = jx * inv + 0.5 * p.g[0], u1 = jy * inv + 0.5 * p.g[1], u2 = jz * inv + 0.5 * p.g[2];
  const V us = 1.5 * (u0 * u0 + u1 * u1 + u2 * u2);
  const V ug = u0 * p.g[0] + u1 * p.g[1] + u2 * p.g[2];
  const double wp = p.wp, wm = p.wm, ap = 1.0 - 0.5 * wp;
  const V A = wp * (1.0 - us) - (3.0 * ap) * ug;
  const V r1 = rho * kW[1], r7 = rho * kW[7];
  const double e2 = 4.5 * wp, o1 = 3.0 * wm;
  f[0] = (1.0 - wp) * f[0] + (rho * kW[0]) * A;  // BGK and TRT alike (even only)
  static_for<kQ / 2>([&](auto h) DFB_LBM_INLINE {
    constexpr int q = 2 * decltype(h)::value + 1, o = q + 1;
    const V rw = q < 7 ? r1 : r7;
    const V cu = cdot_v<q>(u0, u1, u2);
    const V even = rw * (A + cu * (e2 * cu + p.kp[q]));
    const V odd = rw * (o1 * cu + p.km[q]);
    const V fq = f[q], fo = f[o];
    if constexpr (kTrt) {
      const V dp = even - (0.5 * wp) * (fq + fo);
      const V dm = odd - (0.5 * wm) * (fq - fo);
      f[q] = fq + dp + dm;
      f[o] = fo + dp - dm;
    } else {
      f[q] = (1.0 - wp) * fq + (even + odd);
      f[o] = (1.0 - wp) * fo + (even - odd);
    }
  });
}

}  // namespace dfb::lbm::simd
