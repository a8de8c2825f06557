#pragma once
// Local relaxation time of a generalized Newtonian fluid from the cell's non-equilibrium momentum
// flux (no finite differences). With P = Pi^neq + (uF+Fu)/2 = -2 rho c_s^2 tau S and
// gamma = sqrt(2 S:S), the magnitude Q = sqrt(2 P:P) / (2 rho c_s^2) equals tau * gamma, and
// tau = 1/2 + nu(gamma)/c_s^2. For the bi-viscous Bingham law this is solved exactly:
//   yielded:    nu = nu_pl + sigma_y/(rho gamma)   =>  gamma = (Q - sigma_y/(rho c_s^2)) / tau_pl
//   unyielded:  nu = nu_max (the documented cap)   =>  gamma = Q / tau_cap
// Herschel-Bulkley: nu = (sigma_y + K gamma^n)/(rho gamma), capped at nu_max, solved by bisection
// with a fixed iteration count (deterministic). The result is not yet clamped to [tau_min,tau_max].

#include <array>
#include <cmath>

#include "lbm_solver/physics/model.hpp"

namespace dfb::lbm {

inline double flux_magnitude(const std::array<double, 6>& p, double rho) {
  const double pp =
      p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + 2.0 * (p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
  return std::sqrt(2.0 * pp) / (2.0 * rho * kCs2);
}

// Shear rate gamma implied by Q for a given rheology (lattice units).
inline double shear_rate(const Rheology& r, double q, double rho) {
  const double ys = r.sigma_y / rho;
  const double tau_cap = 0.5 + r.nu_max / kCs2;
  if (r.kind == RheologyKind::kBingham) {
    const double tau_pl = 0.5 + r.nu / kCs2;
    const double gamma_c = ys / (r.nu_max - r.nu);  // where nu_pl + ys/gamma = nu_max
    if (q <= tau_cap * gamma_c) return q / tau_cap;
    return (q - ys / kCs2) / tau_pl;
  }
  if (r.kind == RheologyKind::kHerschelBulkley) {
    const double kk = r.k / rho;
    // Q(gamma) = gamma/2 + (ys + kk gamma^n)/c_s^2 on the yielded branch, increasing in gamma.
    auto qy = [&](double g) { return 0.5 * g + (ys + kk * std::pow(g, r.n)) / kCs2; };
    double lo = 0.0, hi = 2.0 * q + 1e-300;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (qy(mid) < q ? lo : hi) = mid;
    }
    const double g = 0.5 * (lo + hi);
    const double nu = g > 0 ? (ys + kk * std::pow(g, r.n)) / g : r.nu_max;
    if (nu >= r.nu_max) return q / tau_cap;
    return g;
  }
  return q / (0.5 + r.nu / kCs2);
}

// Unclamped local relaxation time.
inline double rheology_tau(const Rheology& r, const std::array<double, 6>& p, double rho) {
  const double q = flux_magnitude(p, rho);
  const double g = shear_rate(r, q, rho);
  if (!(g > 0.0)) return 0.5 + r.nu_max / kCs2;
  return q / g;
}

}  // namespace dfb::lbm
