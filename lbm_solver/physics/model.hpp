#pragma once
// Physical model parameters: the SI specification a scene gives (ModelSpec) and its lattice-unit
// form (LatticeModel) that the kernels read. make_lattice_model() is the only conversion and
// validates every value, throwing std::invalid_argument that names parameter, value and range.

#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/units.hpp"

namespace dfb::lbm {

enum class Collision { kBgk, kTrt };
enum class RheologyKind { kNewtonian, kBingham, kHerschelBulkley };

struct FluidSpec {
  RheologyKind rheology = RheologyKind::kNewtonian;
  double viscosity = 1e-3;     // dynamic [Pa s]: Newtonian viscosity or Bingham plastic viscosity
  double yield_stress = 0.0;   // [Pa], Bingham and Herschel-Bulkley
  double consistency = 0.0;    // Herschel-Bulkley K [Pa s^n]
  double flow_index = 1.0;     // Herschel-Bulkley n
  double max_viscosity = 0.0;  // cap on the apparent viscosity [Pa s]; 0: the cap is tau_max
};

struct ModelSpec {
  Units units{1.0, 1.0, 1.0};
  FluidSpec fluid;
  Vec3 gravity;  // [m/s^2], any direction
  Collision collision = Collision::kBgk;
  double trt_magic = 3.0 / 16.0;  // TRT Lambda
  double tau_min = 0.5 + 1e-3;    // relaxation-time bounds (lattice); clamps are counted
  double tau_max = 5.0;
  double grain_tau = 1.0;    // relaxation time inside grains (higher viscosity there)
  double fs_kappa = 1e-3;    // free-surface conversion threshold on the fill level
  double gas_density = 1.0;  // lattice density of the gas (atmospheric pressure)
};

// Lattice-unit rheology. ys and k are divided by the local density in the kernel.
struct Rheology {
  RheologyKind kind = RheologyKind::kNewtonian;
  double nu = 0;       // Newtonian or plastic kinematic viscosity
  double sigma_y = 0;  // yield stress
  double k = 0;        // HB consistency
  double n = 1;        // HB flow index
  double nu_max = 0;   // apparent viscosity cap (kinematic, at density 1)
};

struct LatticeModel {
  Collision collision = Collision::kBgk;
  double trt_magic = 3.0 / 16.0;
  double tau0 = 1.0;  // Newtonian relaxation time (or plastic one for Bingham)
  Rheology rheology;
  double tau_min = 0.501, tau_max = 5.0;
  double g[3] = {0, 0, 0};
  double grain_tau = 1.0;
  double fs_kappa = 1e-3;
  double gas_density = 1.0;
};

LatticeModel make_lattice_model(const ModelSpec& spec);

}  // namespace dfb::lbm
