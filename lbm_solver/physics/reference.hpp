#pragma once
// Plain, obvious twin of the optimized kernels, kept as their test oracle: array-of-structures
// storage, push streaming into a fresh array, then a separate collision loop. Covers walls
// (moving), closed and periodic faces, body force, rheology, TRT and grains; not the free
// surface or outflow. Slow by design.

#include <array>
#include <vector>

#include "lbm_solver/physics/grains.hpp"
#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

// One time step on s (liquid and wall cells only). map may be null (no grains); slot_force,
// when given, receives the IBM force density per slot as in sweep_general.
// Pre: no gas, interface or outflow cells. Post: s.f advanced by one step, s.step + 1.
void reference_step(State& s, const LatticeModel& m, const GrainMap* map = nullptr,
                    std::vector<Vec3>* slot_force = nullptr);

}  // namespace dfb::lbm
