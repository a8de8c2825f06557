#include "lbm_solver/physics/model.hpp"

#include <sstream>
#include <stdexcept>

#include "lbm_solver/physics/validate.hpp"

namespace dfb::lbm {

LatticeModel make_lattice_model(const ModelSpec& spec) {
  const Units& un = spec.units;
  const FluidSpec& fl = spec.fluid;
  LatticeModel m;
  m.collision = spec.collision;
  require_in_range("trt_magic", spec.trt_magic, 1e-3, 1.0);
  m.trt_magic = spec.trt_magic;
  require_in_range("tau_min", spec.tau_min, 0.5 + 1e-6, 2.0);
  require_in_range("tau_max", spec.tau_max, spec.tau_min, 1e3);
  m.tau_min = spec.tau_min;
  m.tau_max = spec.tau_max;
  require_in_range("grain_tau", spec.grain_tau, spec.tau_min, spec.tau_max);
  m.grain_tau = spec.grain_tau;
  require_in_range("fs_kappa", spec.fs_kappa, 0.0, 0.1);
  m.fs_kappa = spec.fs_kappa;
  require_in_range("gas_density", spec.gas_density, 0.5, 1.5);
  m.gas_density = spec.gas_density;
  const double g[3] = {spec.gravity.x, spec.gravity.y, spec.gravity.z};
  for (int a = 0; a < 3; ++a) {
    m.g[a] = un.acceleration_to_lattice(g[a]);
    require_in_range("gravity (lattice units, component " + std::to_string(a) + ")", m.g[a], -0.01,
                     0.01);
  }

  require_above("fluid.viscosity", fl.viscosity, 0.0);
  Rheology& r = m.rheology;
  r.kind = fl.rheology;
  r.nu = un.kinematic_viscosity_to_lattice(fl.viscosity / un.rho());
  m.tau0 = 0.5 + r.nu / kCs2;
  if (r.kind == RheologyKind::kNewtonian) {
    if (m.tau0 < m.tau_min || m.tau0 > m.tau_max) {
      std::ostringstream os;
      os << "parameter 'fluid.viscosity' = " << fl.viscosity << " Pa s gives tau = " << m.tau0
         << ", outside [tau_min, tau_max] = [" << m.tau_min << ", " << m.tau_max
         << "]; change dt or dx (tau = 1/2 + 3 nu dt/dx^2)";
      throw std::invalid_argument(os.str());
    }
    return m;
  }
  require_in_range("fluid.yield_stress", fl.yield_stress, 0.0, 1e9);
  r.sigma_y = un.stress_to_lattice(fl.yield_stress);
  if (r.kind == RheologyKind::kHerschelBulkley) {
    require_in_range("fluid.flow_index", fl.flow_index, 0.1, 3.0);
    require_in_range("fluid.consistency", fl.consistency, 0.0, 1e9);
    r.n = fl.flow_index;
    r.k = un.consistency_to_lattice(fl.consistency, fl.flow_index);
  }
  const double nu_cap_tau = (m.tau_max - 0.5) * kCs2;
  if (fl.max_viscosity == 0.0) {
    r.nu_max = nu_cap_tau;
  } else {
    require_in_range("fluid.max_viscosity", fl.max_viscosity, fl.viscosity, 1e12);
    r.nu_max = un.kinematic_viscosity_to_lattice(fl.max_viscosity / un.rho());
  }
  if (r.kind == RheologyKind::kBingham && r.nu_max <= r.nu) {
    throw std::invalid_argument(
        "parameter 'fluid.max_viscosity' (or tau_max) gives a cap not above the plastic "
        "viscosity; raise tau_max or max_viscosity");
  }
  return m;
}

}  // namespace dfb::lbm
