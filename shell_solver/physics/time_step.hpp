#pragma once
// Stable explicit time step of the central-difference scheme: dt = safety * 2 / omega_max with
// omega_max^2 the largest eigenvalue of M^-1 K (lumped mass, consistent tangent at the current
// state, constrained dofs removed), estimated by power iteration. The membrane and bending parts
// are estimated separately to name the binding limit.

#include <string>

#include "shell_solver/physics/model.hpp"

namespace dfb::shell {

struct TimeStepLimit {
  double dt = 0;      ///< largest stable step times the safety factor [s]
  std::string limit;  ///< what binds it, e.g. "bending stiffness (omega_max = ... rad/s)"
};

/// safety in (0,1]; iterations of the power method (>= 10).
TimeStepLimit stable_time_step(const ShellModel& model, const double* u, double safety = 0.8,
                               int iterations = 300);

/// Largest eigenvalue of M^-1 K over the free dofs by power iteration (deterministic start).
double max_eigenvalue_mass_stiffness(const ShellModel& model, const BlockSparse& K, int iterations);

/// y = K x over all dofs with the rows and columns of fixed dofs dropped (set to zero).
void block_matvec_free(const ShellModel& model, const BlockSparse& K, const double* x, double* y);

}  // namespace dfb::shell
