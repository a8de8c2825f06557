#pragma once
// General fused pull stream-collide over flagged cells: bounce-back on (moving) walls and on
// non-periodic faces, zero-gradient outflow cells (mass counted), free-surface interface cells
// (gas-side reconstruction and mass exchange, Koerner et al. 2005), immersed-grain forcing and
// generalized-Newtonian rheology. Features a scene does not use are compiled out.
//
// Modes (SweepInput::mode):
//   kTwoArrays  pull from in.fin into in.fout (State::f layout in both; they do not alias).
//   kPush       first step of an AA pair (Bailey et al. 2009), in place (fin == fout): cell x
//               pulls f_q from slot q of x - c_q and sends its post-collision f_q to slot opp(q)
//               of x + c_q (to slot q of x itself beyond a closed face). Afterwards the array is
//               in the "pushed" layout (f_index, state.hpp).
//   kLocal      second step, in place: cell x reads f_q from its own slot opp(q) and writes its
//               post-collision f_q to its own slot q, which restores the State::f layout.
//   Each memory location is read and written by one cell only, except the values a cell reads
//   as its own previous distributions (mass exchange, gas side, outflow): interface cells and
//   cells next to outflow cells therefore take them from in.snap (taken before the sweep),
//   which requires that no liquid cell touches a gas cell (convert_cells keeps it so). The
//   results are bit for bit those of two kTwoArrays steps.
// Pre:  in.fin/in.fout hold kQ * grid.stride() doubles; only liquid and interface cells are
//       updated, every other cell of fout is left untouched (in place: is zero again after the
//       pair if it was zero before).
// Post: for liquid cells mass = density; for interface cells mass += exchanged mass; rho_out holds
//       the new density of every updated cell; grain_force[slot] holds the IBM force density of
//       each grain cell; row_outflow[y + ny z] the mass that left through outflow cells.
//       The result does not depend on the number of threads.

#include <cstdint>
#include <vector>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

struct SweepFeatures {
  bool free_surface = false;
  bool grains = false;
  bool rheology = false;
};

enum class SweepMode : std::uint8_t { kTwoArrays, kPush, kLocal };

struct SweepInput {
  SweepMode mode = SweepMode::kTwoArrays;
  const Grid* grid = nullptr;
  const LatticeModel* model = nullptr;
  const double* fin = nullptr;
  double* fout = nullptr;
  const Cell* flag = nullptr;
  const std::uint8_t* wall_tag = nullptr;
  const Vec3* wall_velocity = nullptr;
  double* mass = nullptr;                    // free surface and liquid mass, updated in place
  const double* fill = nullptr;              // fill levels of the previous step (read only)
  double* rho_out = nullptr;                 // size cells
  const std::int32_t* grain_slot = nullptr;  // per cell: slot index or -1 (grains only)
  const Vec3* slot_velocity = nullptr;       // rigid-body velocity at each slot's cell (lattice)
  Vec3* slot_force = nullptr;                // out: IBM force density on the fluid per slot
  double* row_outflow = nullptr;             // size ny*nz
  // In place only: per cell the index k of its snapshot or -1; snap[k * kQ + q] is the cell's
  // own post-collision f_q of the previous step (cell-major: a cell's 19 values in three cache
  // lines). Required for interface cells and for liquid or interface cells next to outflow
  // cells.
  const std::int32_t* snap_of_cell = nullptr;
  const double* snap = nullptr;
  // Out (in place): snap_next[k * kQ + q] receives the post-collision f_q of the cell
  // with snapshot index k (the next step's snapshot of the cells that keep one).
  double* snap_next = nullptr;
  std::uint64_t in_place_violations = 0;  // out: in place, liquid cells found touching gas
  // Optional neighbour tables from axis_table() (state.hpp; built per call when null).
  const std::vector<int>* axis[3] = {nullptr, nullptr, nullptr};
  std::uint64_t clamp_low = 0, clamp_high = 0;  // out: counts this sweep
};

void sweep_general(SweepInput& in, const SweepFeatures& features);

}  // namespace dfb::lbm
