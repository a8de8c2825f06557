#include "lbm_solver/physics/collide_cell.hpp"

#include "lbm_solver/physics/rheology.hpp"

namespace dfb::lbm {

template <bool kGrains, bool kRheo, bool kTrt>
double collide_cell(const LatticeModel& m, const SweepInput& in, std::size_t idx, double* f,
                    std::uint64_t& n_low, std::uint64_t& n_high) {
  double rho, j[3];
  moments(f, rho, j);
  double F[3] = {rho * m.g[0], rho * m.g[1], rho * m.g[2]};
  double tau = m.tau0;
  bool in_grain = false;
  if constexpr (kGrains) {
    const std::int32_t s = in.grain_slot[idx];
    if (s >= 0) {
      // p = rho (u_g - u_f): relaxes the fluid towards the grain (docs/lbm.md, IBM sign).
      const Vec3 ug = in.slot_velocity[s];
      const double p[3] = {rho * ug.x - (j[0] + 0.5 * F[0]), rho * ug.y - (j[1] + 0.5 * F[1]),
                           rho * ug.z - (j[2] + 0.5 * F[2])};
      in.slot_force[s] = {p[0], p[1], p[2]};
      F[0] += p[0];
      F[1] += p[1];
      F[2] += p[2];
      tau = m.grain_tau;
      in_grain = true;
    }
  }
  const double u[3] = {(j[0] + 0.5 * F[0]) / rho, (j[1] + 0.5 * F[1]) / rho,
                       (j[2] + 0.5 * F[2]) / rho};
  double feq[kQ], s[kQ];
  equilibrium(rho, u, feq);
  if constexpr (kRheo) {
    if (!in_grain) {
      tau = rheology_tau(m.rheology, strain_flux(f, feq, u, F), rho);
      if (tau < m.tau_min) {
        tau = m.tau_min;
        ++n_low;
      } else if (tau > m.tau_max) {
        tau = m.tau_max;
        ++n_high;
      }
    }
  }
  guo_source(u, F, s);
  const double omega = 1.0 / tau;
  if constexpr (kTrt) {
    relax_trt(f, feq, s, omega, trt_omega_minus(omega, m.trt_magic));
  } else {
    relax_bgk(f, feq, s, omega);
  }
  return rho;
}

#define DFB_COLLIDE_CELL(G, R, T)                                                            \
  template double collide_cell<G, R, T>(const LatticeModel&, const SweepInput&, std::size_t, \
                                        double*, std::uint64_t&, std::uint64_t&);
DFB_COLLIDE_CELL(false, false, false)
DFB_COLLIDE_CELL(false, false, true)
DFB_COLLIDE_CELL(false, true, false)
DFB_COLLIDE_CELL(false, true, true)
DFB_COLLIDE_CELL(true, false, false)
DFB_COLLIDE_CELL(true, false, true)
DFB_COLLIDE_CELL(true, true, false)
DFB_COLLIDE_CELL(true, true, true)
#undef DFB_COLLIDE_CELL

}  // namespace dfb::lbm
