// Builds the LBM model of a scene: lattice box, units and time step, rheology, walls (the
// scene's walls voxelized), outflow boxes and the initial fluid. Scene errors name the file,
// line and key; the time step comes with the limit that set it.
#pragma once

#include <string>
#include <vector>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"
#include "lbm_solver/physics/units.hpp"

namespace dfb::scene {
class Node;
}

namespace dfb::lbm {

struct SceneFluid {
  State state;  // finalized: flags, fill levels and distributions at rest
  ModelSpec spec;
  TimeStepChoice step;
  double placed_volume = 0;        // m^3 of fluid at the start
  std::vector<std::string> notes;  // what a user should know (logged by the driver)
};

SceneFluid build_fluid(const scene::Node& root);

}  // namespace dfb::lbm
