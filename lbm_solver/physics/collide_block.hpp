#pragma once
// Helpers shared by the vectorized kernels (simd.hpp, bulk_lanes.hpp): compile-time loops over
// the directions, and the per-sweep parameters of the bulk collision and its grain data.

#include <cmath>
#include <cstdint>
#include <utility>

#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/model.hpp"

namespace dfb::lbm {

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

}  // namespace dfb::lbm
