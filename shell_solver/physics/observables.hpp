#pragma once
// What a driver reads from the shell between steps: the DEM contact nodes, support reactions,
// energies, largest displacement. Pure functions of model and state.

#include <vector>

#include "shell_solver/physics/model.hpp"

namespace dfb::shell {

/// Contact points for the DEM = control-mesh nodes (as in the paper), structure of arrays.
struct ContactNodes {
  std::vector<int> ids;
  std::vector<Vec3> position;  ///< deformed control-node position [m]
  std::vector<Vec3> velocity;  ///< [m/s]
  std::vector<Vec3> normal;    ///< unit area-weighted normal of the deformed control mesh
};

/// All nodes if `subset` is empty, else the listed node ids in the given order.
ContactNodes contact_nodes(const ShellModel& model, const ShellState& s,
                           const std::vector<int>& subset = {});

/// Support reactions: force the supports exert on the shell at each fixed dof,
/// R = f_int(u) + M a - f_ext (zero at free dofs), num_dofs values.
std::vector<double> support_reactions(const ShellModel& model, const ShellState& s);

/// Displacement of the limit surface at control node `node` (Loop limit masks: interior
/// (1 - n chi) u + chi sum u_j with chi = 1/(3/(8 beta) + n); boundary 2/3 u + 1/6 (u_b1 + u_b2);
/// corner u). Use this, not the control-node value, to compare with continuum solutions.
Vec3 limit_displacement_at_node(const ShellModel& model, const double* u, int node);

/// Total coupling (DEM) force on the shell and its component along the deformed control-mesh
/// normals, sum_i f_i . n_i (the paper's "force normal to the deformed surface").
struct CouplingForceSummary {
  Vec3 total{0, 0, 0};  ///< [N]
  double normal = 0;    ///< [N]
};
CouplingForceSummary coupling_force_summary(const ShellModel& model, const ShellState& s);

struct EnergySummary {
  double membrane = 0;          ///< stretching energy [J]
  double bending = 0;           ///< bending energy [J]
  double kinetic = 0;           ///< 1/2 v^T M v [J]
  double max_displacement = 0;  ///< largest nodal displacement magnitude [m]
  double total() const { return membrane + bending + kinetic; }
};
EnergySummary energy_summary(const ShellModel& model, const ShellState& s);

}  // namespace dfb::shell
