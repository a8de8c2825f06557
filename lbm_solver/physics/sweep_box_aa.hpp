#pragma once
// AA-pattern (Bailey et al. 2009) version of sweep_box: two time steps on ONE array, in place.
// Same physics and the same collision code (simd::collide_lanes) as sweep_box, on the same
// inputs, so two AA steps give bit for bit what two sweep_box steps give.
//
// With the State::f layout f[q][x] = post-collision distribution q of cell x ("canonical"):
//   step 1 (neighbours): cell x pulls f[q][x - c_q], collides, and writes its new post-collision
//           value of direction q to slot opp(q) of its neighbour x + c_q, i.e. already streamed
//           and swapped. Cell x reads exactly the 19 slots it writes, so the cells are
//           independent and the sweep works in place in any order and for any thread count.
//   step 2 (local): cell x reads its incoming distribution q from its own slot opp(q),
//           collides, and writes direction q to its own slot q: the canonical layout again.
// Between the two steps the array is in the streamed, swapped layout; only the pair is exposed.
//
// Pre:  f holds kQ * grid.stride() doubles (State::f layout); the box conditions of sweep_box.
// Post: f = two steps later, canonical layout; padding between the directions untouched.

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

void sweep_box_aa_pair(const Grid& grid, const LatticeModel& model, double* f);

}  // namespace dfb::lbm
