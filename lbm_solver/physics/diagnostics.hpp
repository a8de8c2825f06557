#pragma once
// Conservation and stability figures of a State, and divergence detection. Sums run in cell
// order within each z plane and then over the planes in order, so the figures are identical for
// any thread count.

#include <cstdint>
#include <optional>
#include <string>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

struct Diagnostics {
  std::int64_t step = 0;
  double fluid_mass = 0;      // [kg] liquid + interface cells
  Vec3 momentum;              // [kg m/s]
  double kinetic_energy = 0;  // [J]
  double max_lattice_speed = 0;
  double outflow_mass = 0;  // [kg], cumulative
  std::uint64_t clamp_low = 0, clamp_high = 0;
  std::int64_t liquid_cells = 0, interface_cells = 0;
  // [kg] in the cells x < x_cut (lattice index) of the call, e.g. the fluid upstream of a
  // barrier (0 when x_cut is 0).
  double mass_upstream = 0;
};

// Velocities are the physical u = (sum f c - rho g / 2) / rho of the stored post-collision f
// (grain forcing is not subtracted, so inside grains this is approximate).
// pushed: f in the pushed layout (state.hpp, f_index), as Solver may leave it between calls.
Diagnostics diagnose(const State& s, const LatticeModel& m, const Units& u, bool pushed = false,
                     int x_cut = 0);

struct DivergenceLimits {
  double max_lattice_speed = 0.35;  // ~ Mach 0.6
  double max_relative_mass_drift = 1e-6;
};

struct Divergence {
  std::string criterion;  // "NaN", "negative density", "lattice speed", "mass drift"
  int x = -1, y = -1, z = -1;
  std::int64_t step = 0;
  std::string message;
};

// reference_mass: lattice mass at the start (outflow is added back before comparing).
std::optional<Divergence> check_divergence(const State& s, const LatticeModel& m,
                                           double reference_mass, const DivergenceLimits& lim,
                                           bool pushed = false);

// Both in one pass over the lattice (what a driver calls after every window): the figures, and
// the first divergence in cell order (the figures are then incomplete).
struct Inspection {
  Diagnostics diagnostics;
  std::optional<Divergence> divergence;
};
Inspection inspect(const State& s, const LatticeModel& m, const Units& u, double reference_mass,
                   const DivergenceLimits& lim, bool pushed = false, int x_cut = 0);

// Lattice fluid mass: density of liquid cells plus tracked mass of interface cells.
double lattice_mass(const State& s);  // (the usual layout: Solver::state())

}  // namespace dfb::lbm
