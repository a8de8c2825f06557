#include "lbm_solver/physics/units.hpp"

#include <cmath>

#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/validate.hpp"

namespace dfb::lbm {

Units::Units(double dx, double dt, double rho) : dx_(dx), dt_(dt), rho_(rho) {
  require_above("dx", dx, 0.0);
  require_above("dt", dt, 0.0);
  require_above("density", rho, 0.0);
}

double Units::consistency_to_lattice(double k, double n) const {
  // tau = K gamma^n; kinematic K/rho has units m^2 s^(n-2).
  return k / rho_ * std::pow(dt_, 2.0 - n) / (dx_ * dx_);
}

TimeStepChoice choose_time_step(const TimeStepInputs& in) {
  require_above("dx", in.dx, 0.0);
  require_above("top_speed", in.top_speed, 0.0);
  require_in_range("mach_max", in.mach_max, 1e-6, 0.5);
  require_in_range("gravity", in.gravity, 0.0, 1e6);
  require_in_range("g_lattice_max", in.g_lattice_max, 1e-12, 0.1);
  require_in_range("nu_max", in.nu_max, 0.0, 1e12);
  require_above("tau_max", in.tau_max, 0.5);
  TimeStepChoice c{in.mach_max * std::sqrt(kCs2) * in.dx / in.top_speed, "lattice Mach"};
  if (in.gravity > 0) {
    const double dt_g = std::sqrt(in.g_lattice_max * in.dx / in.gravity);
    if (dt_g < c.dt) c = {dt_g, "gravity"};
  }
  if (in.nu_max > 0) {
    const double dt_tau = (in.tau_max - 0.5) * kCs2 * in.dx * in.dx / in.nu_max;
    if (dt_tau < c.dt) c = {dt_tau, "tau_max"};
  }
  return c;
}

}  // namespace dfb::lbm
