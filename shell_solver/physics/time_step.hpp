#pragma once
// Stable explicit time step of the central-difference scheme: dt = safety * 2 / omega_max with
// omega_max^2 the largest eigenvalue of M^-1 K (lumped mass, consistent tangent at the current
// state, constrained dofs removed), estimated by power iteration (one tangent assembly). The
// binding limit is named by splitting the top mode's stiffness phi.K.phi into its membrane and
// bending parts (directional derivatives of the two internal-force parts).

#include <string>
#include <vector>

#include "shell_solver/physics/model.hpp"

namespace dfb::shell {

struct TimeStepLimit {
  double dt = 0;      ///< largest stable step times the safety factor [s]
  std::string limit;  ///< what binds it, e.g. "bending stiffness (omega_max = ... rad/s)"
};

/// safety in (0,1]; iterations of the power method (>= 10).
TimeStepLimit stable_time_step(const ShellModel& model, const double* u, double safety = 0.8,
                               int iterations = 300);

/// Largest eigenvalue of M^-1 K over the free dofs by power iteration (deterministic start),
/// stopping early once the Rayleigh quotient changes by less than rel_tol over 10 iterations.
/// mode, if given, receives the eigenvector (displacement form, num_dofs values).
double max_eigenvalue_mass_stiffness(const ShellModel& model, const BlockSparse& K, int iterations,
                                     std::vector<double>* mode = nullptr, double rel_tol = 0.0);

/// y = K x over all dofs with the rows and columns of fixed dofs dropped (set to zero).
void block_matvec_free(const ShellModel& model, const BlockSparse& K, const double* x, double* y);

}  // namespace dfb::shell
