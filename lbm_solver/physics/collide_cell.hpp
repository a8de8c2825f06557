#pragma once
// Scalar collision of one pulled cell of sweep_general (any rheology; Herschel-Bulkley cells
// take this path): gravity and immersed-grain forcing (Guo), the rheology's relaxation time with
// the clamp counted, BGK or TRT. f holds the pulled distributions on entry and the
// post-collision ones on return; returns the density; writes in.slot_force of a grain cell.
// Out of line in its own file: one instance per physics, shared by the three sweep modes, so
// that they compute the same bits (inlined into each mode, the compiler contracted the
// multiply-adds differently: differences of 1e-18 after a few steps, lbm_InPlace.*).

#include <cstddef>
#include <cstdint>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/sweep_general.hpp"

namespace dfb::lbm {

template <bool kGrains, bool kRheo, bool kTrt>
double collide_cell(const LatticeModel& m, const SweepInput& in, std::size_t idx, double* f,
                    std::uint64_t& n_low, std::uint64_t& n_high);

}  // namespace dfb::lbm
